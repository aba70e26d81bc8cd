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
