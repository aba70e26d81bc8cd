# SPDX-License-Identifier: MIT
# The installed package as a third party sees it (consumers, pkg-config, exported symbols,
# examples). A shared build has only these: the unit tests reach internals it does not export.
include(${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/packaging.cmake)
if(BUILD_SHARED_LIBS)
  return()
endif()

find_package(GTest 1.10 REQUIRED CONFIG)
include(GoogleTest)

# All unit tests in one executable (every tests/*_test.cpp must be listed here).
set(VAC_TEST_SOURCES
  animation_test.cpp
  binary_index_test.cpp
  binary_test.cpp
  binary_wire_test.cpp
  builder_test.cpp
  conformance_coverage_test.cpp
  eval_test.cpp
  extreme_values_test.cpp
  gen_test.cpp
  hostile_test.cpp
  io_test.cpp
  kept_content_test.cpp
  invariants_catalogue_test.cpp
  limits_exact_test.cpp
  limits_test.cpp
  locale_test.cpp
  number_fast_test.cpp
  query_test.cpp
  render_test.cpp
  reports_test.cpp
  slice_test.cpp
  svg_import_test.cpp
  svg_test.cpp
  validate_animated_cycle_test.cpp
  validate_geometry_test.cpp
  validate_parallel_test.cpp
  validate_structure_test.cpp
  validate_time_test.cpp
  validate_topology_test.cpp
  vpaint_curves_test.cpp
  vpaint_export_test.cpp
  vpaint_import_test.cpp
  vpaint_render_test.cpp
  xml_differential_test.cpp
  xml_reader_test.cpp
  xml_roundtrip_test.cpp
  xml_wellformed_test.cpp
  vpaint_wellformed_test.cpp
  test_util.cpp)
add_executable(vac_tests ${VAC_TEST_SOURCES})
list(TRANSFORM VAC_TEST_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
vac_check_listed("tests/*_test.cpp" ${VAC_TEST_SOURCES})
target_link_libraries(vac_tests PRIVATE vac::vac GTest::gtest_main)
target_include_directories(vac_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/fuzz)
vac_set_sanitizers(vac_tests)
# VAC_SHARED_DIR (top-level CMakeLists.txt): the team's VPaint torus and its renders.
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
# The XML parse stage against libxml2 (xml_differential_test.cpp, fuzz/xml_differential.cpp).
find_package(LibXml2 QUIET)
if(LibXml2_FOUND)
  target_sources(vac_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/xml_differential.cpp)
  target_include_directories(vac_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  target_link_libraries(vac_tests PRIVATE vac_xml vac_util LibXml2::LibXml2 pugixml::pugixml)
  target_compile_definitions(vac_tests PRIVATE VAC_HAVE_LIBXML2=1)
endif()
gtest_discover_tests(vac_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
# The XML reader's peak heap: its own executable, as it replaces the allocation functions.
add_executable(vac_xml_memory_test xml_memory.cpp)
target_link_libraries(vac_xml_memory_test PRIVATE vac::vac vac_xml vac_util pugixml::pugixml GTest::gtest_main)
target_include_directories(vac_xml_memory_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
vac_set_sanitizers(vac_xml_memory_test)
gtest_discover_tests(vac_xml_memory_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Command-line behaviour, through CTest (exit codes and key output).
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/conformance.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/schema.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/headers.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/reports.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/compile_fail.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/docs.cmake)

# The binary encoding's tests (binary_test.cpp) also parse payloads with the generated code,
# the independent oracle (the library itself does not link libprotobuf).
if(TARGET vac_binary)
  target_sources(vac_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/binary_oracle.cpp)
  target_link_libraries(vac_tests PRIVATE vac_proto)
  target_compile_definitions(vac_tests PRIVATE VAC_HAVE_BINARY=1)
endif()

# The HTML player, the HTML report and the animated SVG in headless Chromium (skipped when
# chromium is absent; scripts/deps.sh installs it), and sharded batch runs.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET vac-view)
  add_test(NAME browser.player
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/player_test.py
      --tools $<TARGET_FILE_DIR:vac-view> --work ${CMAKE_CURRENT_BINARY_DIR}/browser
      --conformance ${PROJECT_SOURCE_DIR}/conformance
      --torus ${VAC_SHARED_DIR}/data/vpaint/1.6/torus.vec)
  set_tests_properties(browser.player PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS browser)
  add_test(NAME cli.batch
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.py
      --tools $<TARGET_FILE_DIR:vac-view> --work ${CMAKE_CURRENT_BINARY_DIR}/batch
      --conformance ${PROJECT_SOURCE_DIR}/conformance)
  set_tests_properties(cli.batch PROPERTIES TIMEOUT 120 LABELS cli)
endif()

# The out-of-memory contract (vac/vac.hpp): a failing allocator under every reader, writer,
# validate() and slice(). Its own executable: it replaces the global operator new.
add_executable(vac_out_of_memory out_of_memory.cpp)
target_link_libraries(vac_out_of_memory PRIVATE vac::vac)
vac_set_sanitizers(vac_out_of_memory)
add_test(NAME api.out_of_memory
  COMMAND vac_out_of_memory ${PROJECT_SOURCE_DIR}/conformance/valid/eval-face-morph.vac)
set_tests_properties(api.out_of_memory PROPERTIES TIMEOUT 120 LABELS unit)
