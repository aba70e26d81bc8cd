# SPDX-License-Identifier: MIT
# Every report is UTF-8 and every JSON report and JSON slice matches its schema, whatever the
# input (spec 9.4, 9.6, 6.12.1): tests/check_reports.py.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET vac-validate AND TARGET vac-slice AND TARGET vac-convert)
  add_test(NAME reports.utf8_json_schema
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reports.py
      $<TARGET_FILE:vac-validate> $<TARGET_FILE:vac-slice> $<TARGET_FILE:vac-convert>
      ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reports-work)
  set_tests_properties(reports.utf8_json_schema PROPERTIES LABELS conformance TIMEOUT 300)
endif()
