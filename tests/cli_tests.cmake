# CLI tests: each checks an exit status and, where it matters, the output.
set(CONF ${PROJECT_SOURCE_DIR}/conformance)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(vac_cli_test name)
  cmake_parse_arguments(T "" "EXIT;MATCH" "COMMAND" ${ARGN})
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=${T_EXIT} "-DMATCH=${T_MATCH}"
      "-DCMD=${T_COMMAND}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

vac_cli_test(validate_valid EXIT 0 MATCH "key-cells.vac: valid"
  COMMAND $<TARGET_FILE:vac-validate> ${CONF}/valid/key-cells.vac)
vac_cli_test(validate_help EXIT 0 MATCH "usage: vac-validate"
  COMMAND $<TARGET_FILE:vac-validate> --help)
vac_cli_test(validate_version EXIT 0 MATCH "format 1.0"
  COMMAND $<TARGET_FILE:vac-validate> --version)
vac_cli_test(validate_no_args EXIT 2 MATCH "no input file"
  COMMAND $<TARGET_FILE:vac-validate>)
vac_cli_test(validate_bad_option EXIT 2 MATCH "unknown option"
  COMMAND $<TARGET_FILE:vac-validate> --frobnicate x.vac)
vac_cli_test(validate_missing_file EXIT 2 MATCH "IO_ERROR"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/does-not-exist.vac)
vac_cli_test(validate_empty EXIT 2 MATCH "XML_SYNTAX: the input is empty"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/empty.vac)
vac_cli_test(validate_truncated EXIT 2 MATCH "truncated.vac:[0-9]+:[0-9]+: fatal XML_SYNTAX"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/truncated.vac)
vac_cli_test(validate_not_xml EXIT 2 MATCH "fatal XML_SYNTAX"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/not-xml.vac)
vac_cli_test(validate_garbage EXIT 2 MATCH "fatal XML_SYNTAX"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/garbage.bin)
vac_cli_test(validate_wrong_root EXIT 2 MATCH "fatal NOT_VAC"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/wrong-root.vac)
vac_cli_test(validate_errors EXIT 1 MATCH "unresolved.vac:7:5: error UNRESOLVED_REFERENCE"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/unresolved.vac)
vac_cli_test(validate_json EXIT 1 MATCH "\"code\": \"UNRESOLVED_REFERENCE\""
  COMMAND $<TARGET_FILE:vac-validate> --format json ${DATA}/unresolved.vac)
vac_cli_test(validate_ignore EXIT 0 MATCH "valid"
  COMMAND $<TARGET_FILE:vac-validate> --ignore UNRESOLVED_REFERENCE ${DATA}/unresolved.vac)
vac_cli_test(validate_demote EXIT 0 MATCH "warning UNRESOLVED_REFERENCE"
  COMMAND $<TARGET_FILE:vac-validate> --warning UNRESOLVED_REFERENCE ${DATA}/unresolved.vac)
vac_cli_test(validate_unknown_code EXIT 2 MATCH "unknown issue code"
  COMMAND $<TARGET_FILE:vac-validate> --ignore NO_SUCH_CODE ${DATA}/unresolved.vac)
vac_cli_test(convert_missing_args EXIT 2 MATCH "IN and OUT are required"
  COMMAND $<TARGET_FILE:vac-convert> ${CONF}/valid/key-cells.vac)
vac_cli_test(convert_refuses_errors EXIT 1 MATCH "nothing written"
  COMMAND $<TARGET_FILE:vac-convert> ${DATA}/unresolved.vac ${CMAKE_CURRENT_BINARY_DIR}/never-written.vac)
vac_cli_test(info_counts EXIT 0 MATCH "inbetween closed edges +1"
  COMMAND $<TARGET_FILE:vac-info> ${CONF}/valid/inbetween-cells.vac)
vac_cli_test(info_unreadable EXIT 2 MATCH "fatal XML_SYNTAX"
  COMMAND $<TARGET_FILE:vac-info> ${DATA}/truncated.vac)
