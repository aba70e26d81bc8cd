# SPDX-License-Identifier: MIT
# Every valid conformance file, and our canonical rewrite of it, passes xmllint against the
# schema (spec/vac.xsd).
find_program(XMLLINT xmllint)
if(XMLLINT)
  add_test(NAME schema.valid_files
    COMMAND ${CMAKE_COMMAND} -DXMLLINT=${XMLLINT} -DSCHEMA=${PROJECT_SOURCE_DIR}/spec/vac.xsd
      -DDIR=${PROJECT_SOURCE_DIR}/conformance/valid -DCONVERT=$<TARGET_FILE:vac-convert>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/schema-work -P ${CMAKE_CURRENT_SOURCE_DIR}/run_schema.cmake)
  set_tests_properties(schema.valid_files PROPERTIES LABELS schema)
endif()

# The schema and the reader agree on the lexical forms they accept (spec 7.3, 7.6-7.8), over
# every conformance XML file.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(XMLLINT AND Python3_Interpreter_FOUND)
  add_test(NAME schema.agrees_with_reader
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/xsd_agreement.py ${XMLLINT}
      $<TARGET_FILE:vac-validate> ${PROJECT_SOURCE_DIR}/spec/vac.xsd ${PROJECT_SOURCE_DIR}/conformance)
  set_tests_properties(schema.agrees_with_reader PROPERTIES LABELS schema)
endif()
