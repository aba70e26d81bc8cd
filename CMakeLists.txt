# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(vac VERSION 0.1.0 DESCRIPTION "Vector Animation Complex file format SDK" LANGUAGES C CXX)

set(VAC_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(VAC_TOP_LEVEL ON)
endif()

# A shared build (BUILD_SHARED_LIBS) exports only the public API: the unit tests and the
# fuzzers reach internals, so there the tests are the installed-package checks only
# (tests/install.cmake) and the fuzzers are off.
option(BUILD_SHARED_LIBS "Build shared libraries" OFF)
set(_vac_in_tree ${VAC_TOP_LEVEL})
if(BUILD_SHARED_LIBS)
  set(_vac_in_tree OFF)
endif()
option(VAC_BUILD_TOOLS "Build the command-line tools" ${VAC_TOP_LEVEL})
option(VAC_BUILD_TESTS "Build the tests" ${VAC_TOP_LEVEL})
option(VAC_BUILD_BINARY "Build the binary encoding (needs zlib; its tests need Protobuf)" ON)
option(VAC_BUILD_FUZZERS "Build the fuzz targets (libFuzzer with clang, replay main otherwise)" ${_vac_in_tree})
option(VAC_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" OFF)
option(VAC_BUILD_PYTHON "Build the Python package vac (needs pybind11 and the Python headers)" OFF)
option(VAC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(VAC_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
  "The team's shared material (VPaint files and renders); the tests that need it skip without it")
option(VAC_WERROR "Treat warnings as errors" OFF)
option(VAC_INSTALL "Generate install rules" ON)

# Consumers of the installed package get C++17 from the libraries' usage requirements
# (target_compile_features); this build's own targets are compiled as strict C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Before 1.0 every minor release may change the ABI; from 1.0 on only a major release does.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(VAC_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(VAC_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()

include(GNUInstallDirs)
include(cmake/VacWarnings.cmake)
include(cmake/VacTargets.cmake)

find_package(pugixml 1.13 REQUIRED)
if(VAC_BUILD_BINARY)
  find_package(ZLIB REQUIRED)
  # Only the tests (the independent oracle) and the benchmarks use libprotobuf.
  if((VAC_BUILD_TESTS AND NOT BUILD_SHARED_LIBS) OR VAC_BUILD_BENCH)
    find_package(Protobuf REQUIRED)
  endif()
endif()

configure_file(include/vac/version.hpp.in ${PROJECT_BINARY_DIR}/include/vac/version.hpp @ONLY)

# Each library is one component of the installed package (cmake/VacInstall.cmake). Sources
# are listed by hand; the configuration fails when a file under src/ is in no list.

# vac_util: internal code that several libraries use (cmake/VacTargets.cmake says how).
vac_add_library(util INTERNAL
  src/util/kept_content.cpp
  src/util/platform.cpp
  src/util/number.cpp
  src/util/utf8.cpp
  src/util/write_check.cpp
  src/util/xml_wellformed.cpp)

# vac::core: the model, queries, validator and evaluator. No third-party dependency.
vac_add_library(core
  src/builder.cpp
  src/diagnostics.cpp
  src/document.cpp
  src/number.cpp
  src/query.cpp
  src/read.cpp
  src/report.cpp
  src/types.cpp
  src/write.cpp
  src/version.cpp
  src/validate/animated_cycle.cpp
  src/validate/cells.cpp
  src/validate/chains.cpp
  src/validate/context.cpp
  src/validate/evaluated_geometry.cpp
  src/validate/geometry.cpp
  src/validate/structure.cpp
  src/validate/validate.cpp
  src/validate/workers.cpp
  src/eval/cycles.cpp
  src/eval/evaluator.cpp
  src/eval/sampling.cpp
  src/eval/slice.cpp
  src/eval/slice_text.cpp
  src/eval/svg.cpp
  src/gen/faces.cpp
  src/gen/generate.cpp
  src/gen/strokes.cpp
  src/render/frame.cpp
  src/render/outline.cpp
  src/anim/animation.cpp)
target_link_libraries(vac_core PRIVATE vac_util)
set(VAC_LIBRARIES vac_core)

# vac::xml: the XML encoding (pugixml stays private).
vac_add_library(xml
  src/xml/layer_bodies.cpp
  src/xml/reader.cpp
  src/xml/syntax.cpp
  src/xml/writer.cpp)
target_link_libraries(vac_xml PUBLIC vac_core PRIVATE vac_util pugixml::pugixml)
list(APPEND VAC_LIBRARIES vac_xml)

# vac::binary: the binary encoding (zlib stays private).
if(VAC_BUILD_BINARY)
  add_subdirectory(src/binary)
  list(APPEND VAC_LIBRARIES vac_binary)
endif()

# vac::vpaint: import and export of VPaint .vec files.
vac_add_library(vpaint
  src/vpaint/vec_curves.cpp
  src/vpaint/vec_reader.cpp
  src/vpaint/vec_syntax.cpp
  src/vpaint/vec_writer.cpp)
target_link_libraries(vac_vpaint PUBLIC vac_core PRIVATE vac_xml vac_util pugixml::pugixml)
list(APPEND VAC_LIBRARIES vac_vpaint)

# vac::svgin: static SVG pictures as key drawings for the animation builder (pugixml
# stays private).
vac_add_library(svgin
  src/svgin/geometry.cpp
  src/svgin/reader.cpp
  src/svgin/style.cpp)
target_link_libraries(vac_svgin PUBLIC vac_core PRIVATE vac_util pugixml::pugixml)
list(APPEND VAC_LIBRARIES vac_svgin)

# vac::io: one entry point that reads or writes any encoding built here, detected from the
# content. It links every encoding, so it is its own component: an XML-only consumer
# uses vac::xml and does not need zlib.
vac_add_library(io
  src/io/io.cpp)
target_link_libraries(vac_io PUBLIC ${VAC_LIBRARIES} PRIVATE vac_util)
foreach(lib IN LISTS VAC_LIBRARIES)
  string(TOUPPER ${lib} _def)
  target_compile_definitions(vac_io PRIVATE VAC_HAVE_${_def}=1)
endforeach()
list(APPEND VAC_LIBRARIES vac_io)

get_property(_vac_listed GLOBAL PROPERTY VAC_LISTED_SOURCES)
if(NOT VAC_BUILD_BINARY)
  file(GLOB _vac_unbuilt ${PROJECT_SOURCE_DIR}/src/binary/*.cpp)
  list(APPEND _vac_listed ${_vac_unbuilt})
endif()
vac_check_listed("src/*.cpp" ${_vac_listed})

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

if(VAC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(VAC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(VAC_BUILD_PYTHON)
  if(VAC_SANITIZE)
    message(FATAL_ERROR "VAC_BUILD_PYTHON: a sanitized extension needs a sanitized interpreter; "
      "build the Python package without VAC_SANITIZE")
  endif()
  add_subdirectory(python)
endif()

if(VAC_INSTALL)
  include(cmake/VacInstall.cmake)
endif()
