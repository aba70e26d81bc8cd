cmake_minimum_required(VERSION 3.20)
project(vac VERSION 0.1.0 DESCRIPTION "Vector Animation Complex file format SDK" LANGUAGES C CXX)

set(VAC_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(VAC_TOP_LEVEL ON)
endif()

option(VAC_BUILD_TOOLS "Build the command-line tools" ${VAC_TOP_LEVEL})
option(VAC_BUILD_TESTS "Build the tests" ${VAC_TOP_LEVEL})
option(VAC_BUILD_BINARY "Build the binary encoding (needs Protobuf and zlib)" ON)
option(VAC_BUILD_FUZZERS "Build the fuzz targets (libFuzzer with clang, replay main otherwise)" ${VAC_TOP_LEVEL})
option(VAC_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" OFF)
option(VAC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VAC_WERROR "Treat warnings as errors" OFF)
option(VAC_INSTALL "Generate install rules" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/VacWarnings.cmake)

if(VAC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(pugixml 1.13 REQUIRED)
if(VAC_BUILD_BINARY)
  find_package(Protobuf REQUIRED)
  find_package(ZLIB REQUIRED)
endif()

configure_file(include/vac/version.hpp.in ${PROJECT_BINARY_DIR}/include/vac/version.hpp @ONLY)

# vac_core: the model, queries, validator and evaluator. No third-party dependency.
file(GLOB VAC_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp src/util/*.cpp src/validate/*.cpp src/eval/*.cpp src/gen/*.cpp
  src/render/*.cpp src/anim/*.cpp)
add_library(vac_core ${VAC_CORE_SOURCES})
add_library(vac::core ALIAS vac_core)
target_include_directories(vac_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
vac_set_warnings(vac_core)
set_target_properties(vac_core PROPERTIES EXPORT_NAME core OUTPUT_NAME vac_core)

# vac_xml: the XML encoding (pugixml stays private).
file(GLOB VAC_XML_SOURCES CONFIGURE_DEPENDS src/xml/*.cpp)
add_library(vac_xml ${VAC_XML_SOURCES})
add_library(vac::xml ALIAS vac_xml)
target_link_libraries(vac_xml PUBLIC vac_core PRIVATE pugixml::pugixml)
target_include_directories(vac_xml PRIVATE ${PROJECT_SOURCE_DIR}/src)
vac_set_warnings(vac_xml)
set_target_properties(vac_xml PROPERTIES EXPORT_NAME xml OUTPUT_NAME vac_xml)
set(VAC_LIBRARIES vac_core vac_xml)

# vac_binary: the binary encoding (Protobuf and zlib stay private).
if(VAC_BUILD_BINARY AND EXISTS ${PROJECT_SOURCE_DIR}/src/binary/CMakeLists.txt)
  add_subdirectory(src/binary)
  list(APPEND VAC_LIBRARIES vac_binary)
endif()

# vac_vpaint: import and export of VPaint .vec files.
file(GLOB VAC_VPAINT_SOURCES CONFIGURE_DEPENDS src/vpaint/*.cpp)
if(VAC_VPAINT_SOURCES)
  add_library(vac_vpaint ${VAC_VPAINT_SOURCES})
  add_library(vac::vpaint ALIAS vac_vpaint)
  target_link_libraries(vac_vpaint PUBLIC vac_core PRIVATE vac_xml pugixml::pugixml)
  target_include_directories(vac_vpaint PRIVATE ${PROJECT_SOURCE_DIR}/src)
  vac_set_warnings(vac_vpaint)
  set_target_properties(vac_vpaint PROPERTIES EXPORT_NAME vpaint OUTPUT_NAME vac_vpaint)
  list(APPEND VAC_LIBRARIES vac_vpaint)
endif()

# vac_svgin: static SVG pictures as key drawings for the animation builder (pugixml private).
file(GLOB VAC_SVGIN_SOURCES CONFIGURE_DEPENDS src/svgin/*.cpp)
add_library(vac_svgin ${VAC_SVGIN_SOURCES})
add_library(vac::svgin ALIAS vac_svgin)
target_link_libraries(vac_svgin PUBLIC vac_core PRIVATE pugixml::pugixml)
target_include_directories(vac_svgin PRIVATE ${PROJECT_SOURCE_DIR}/src)
vac_set_warnings(vac_svgin)
set_target_properties(vac_svgin PROPERTIES EXPORT_NAME svgin OUTPUT_NAME vac_svgin)
list(APPEND VAC_LIBRARIES vac_svgin)

# vac_io: one entry point that reads or writes any encoding, detected from the content.
file(GLOB VAC_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
add_library(vac_io ${VAC_IO_SOURCES})
add_library(vac::io ALIAS vac_io)
target_link_libraries(vac_io PUBLIC ${VAC_LIBRARIES})
target_include_directories(vac_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
foreach(lib IN LISTS VAC_LIBRARIES)
  string(TOUPPER ${lib} _def)
  target_compile_definitions(vac_io PRIVATE VAC_HAVE_${_def}=1)
endforeach()
vac_set_warnings(vac_io)
set_target_properties(vac_io PROPERTIES EXPORT_NAME io OUTPUT_NAME vac_io)
list(APPEND VAC_LIBRARIES vac_io)

# vac::vac: everything.
add_library(vac INTERFACE)
add_library(vac::vac ALIAS vac)
target_link_libraries(vac INTERFACE ${VAC_LIBRARIES})
set_target_properties(vac PROPERTIES EXPORT_NAME vac)

if(VAC_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(VAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(VAC_BUILD_FUZZERS AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

if(VAC_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(VAC_INSTALL)
  include(cmake/VacInstall.cmake)
endif()
