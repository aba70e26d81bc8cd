find_package(GTest 1.10 REQUIRED CONFIG)
include(GoogleTest)

# All unit tests in one executable: tests/*_test.cpp.
file(GLOB VAC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vac_tests ${VAC_TEST_SOURCES} test_util.cpp)
target_link_libraries(vac_tests PRIVATE vac::vac GTest::gtest_main)
target_include_directories(vac_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
# The team's shared material (VPaint's torus and its renders): beside the checkout, or at the
# workplace's fixed place for a checkout made elsewhere (as fuzz/build_corpus.sh looks).
set(VAC_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")
if(NOT EXISTS "${VAC_SHARED_DIR}/data/vpaint" AND EXISTS "/work/shared/data/vpaint")
  set(VAC_SHARED_DIR "/work/shared")
endif()
target_compile_definitions(vac_tests PRIVATE
  VAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VAC_BINARY_DIR="${PROJECT_BINARY_DIR}"
  VAC_SHARED_DIR="${VAC_SHARED_DIR}")
if(TARGET vac-validate)
  add_dependencies(vac_tests vac-validate vac-convert vac-slice vac-gen vac-svg)
endif()
# The VPaint render comparison (vpaint_render_test.cpp) decodes PNG files when libpng is there.
find_package(PNG QUIET)
if(PNG_FOUND)
  target_link_libraries(vac_tests PRIVATE PNG::PNG)
  target_compile_definitions(vac_tests PRIVATE VAC_HAVE_PNG=1)
endif()
gtest_discover_tests(vac_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Command-line behaviour, through CTest (exit codes and key output).
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/conformance.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/schema.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/headers.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/reports.cmake)

# A third-party project that find_package(vac)s the installed tree.
if(VAC_INSTALL AND NOT VAC_SANITIZE)
  add_test(NAME install.find_package
    COMMAND ${CMAKE_COMMAND}
      -DVAC_BINARY_DIR=${PROJECT_BINARY_DIR}
      -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
      -DEXAMPLE=${PROJECT_SOURCE_DIR}/conformance/valid/key-cells.vac
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 600)
endif()

# The binary encoding's tests (binary_test.cpp) also parse payloads with the generated code.
if(TARGET vac_binary)
  target_link_libraries(vac_tests PRIVATE protobuf::libprotobuf)
  target_include_directories(vac_tests PRIVATE ${VAC_BINARY_PROTO_DIR})
  target_compile_definitions(vac_tests PRIVATE VAC_HAVE_BINARY=1)
endif()
