# SPDX-License-Identifier: MIT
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
vac_cli_test(validate_tolerance EXIT 0 MATCH "key-cells.vac: valid"
  COMMAND $<TARGET_FILE:vac-validate> --tolerance 1.5e-3 ${CONF}/valid/key-cells.vac)
# Spec 7.6's number grammar: no infinity, no hexadecimal, no sign '+', no spaces.
set(_n 0)
foreach(bad inf 0x10 +1 " 1")
  math(EXPR _n "${_n} + 1")
  vac_cli_test(validate_tolerance_bad_${_n} EXIT 2 MATCH "--tolerance needs a non-negative number"
    COMMAND $<TARGET_FILE:vac-validate> --tolerance ${bad} ${CONF}/valid/key-cells.vac)
endforeach()
vac_cli_test(validate_missing_file EXIT 2 MATCH "IO_ERROR"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/does-not-exist.vac)
vac_cli_test(validate_empty EXIT 2 MATCH "NOT_VAC: the input is empty"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/empty.vac)
vac_cli_test(validate_truncated EXIT 2 MATCH "truncated.vac:[0-9]+:[0-9]+: fatal XML_SYNTAX"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/truncated.vac)
vac_cli_test(validate_not_xml EXIT 2 MATCH "1:1: fatal NOT_VAC: the input is neither XML"
  COMMAND $<TARGET_FILE:vac-validate> ${DATA}/not-xml.vac)
vac_cli_test(validate_garbage EXIT 2 MATCH "fatal NOT_VAC"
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
vac_cli_test(validate_limit EXIT 2 MATCH "fatal LIMIT_CELLS"
  COMMAND $<TARGET_FILE:vac-validate> --limit cells=3 ${CONF}/invalid/LIMIT_CELLS/4-cells.vac)
vac_cli_test(validate_limit_at EXIT 0 MATCH "valid"
  COMMAND $<TARGET_FILE:vac-validate> --limit cells=4 ${CONF}/invalid/LIMIT_CELLS/4-cells.vac)
vac_cli_test(validate_limit_unknown EXIT 2 MATCH "bad limit 'speed=1'"
  COMMAND $<TARGET_FILE:vac-validate> --limit speed=1 ${CONF}/valid/key-cells.vac)
vac_cli_test(validate_limit_negative EXIT 2 MATCH "bad limit"
  COMMAND $<TARGET_FILE:vac-validate> --limit cells=-1 ${CONF}/valid/key-cells.vac)
vac_cli_test(convert_missing_args EXIT 2 MATCH "IN and OUT are required"
  COMMAND $<TARGET_FILE:vac-convert> ${CONF}/valid/key-cells.vac)
vac_cli_test(convert_refuses_errors EXIT 1 MATCH "nothing written"
  COMMAND $<TARGET_FILE:vac-convert> ${DATA}/unresolved.vac ${CMAKE_CURRENT_BINARY_DIR}/never-written.vac)
vac_cli_test(info_counts EXIT 0 MATCH "inbetween closed edges +1"
  COMMAND $<TARGET_FILE:vac-info> ${CONF}/valid/inbetween-cells.vac)
vac_cli_test(info_unreadable EXIT 2 MATCH "fatal XML_SYNTAX"
  COMMAND $<TARGET_FILE:vac-info> ${DATA}/truncated.vac)

# The binary encoding (spec 10): conversion both ways, plain and zlib, and reading by content.
if(TARGET vac_binary)
  set(BIN ${CMAKE_CURRENT_BINARY_DIR}/cli-binary)
  file(MAKE_DIRECTORY ${BIN})
  set(SRC ${CONF}/valid/inbetween-cells.vac)
  vac_cli_test(binary_convert_plain EXIT 0 COMMAND $<TARGET_FILE:vac-convert> ${SRC} ${BIN}/plain.vacb)
  vac_cli_test(binary_convert_zlib EXIT 0
    COMMAND $<TARGET_FILE:vac-convert> --compress zlib --level 9 ${SRC} ${BIN}/zlib.vacb)
  vac_cli_test(binary_convert_to_flag EXIT 0 COMMAND $<TARGET_FILE:vac-convert> --to binary ${SRC} ${BIN}/named-xml.vac)
  vac_cli_test(binary_convert_canonical EXIT 0 COMMAND $<TARGET_FILE:vac-convert> ${SRC} ${BIN}/canonical.vac)
  set_tests_properties(cli.binary_convert_plain cli.binary_convert_zlib cli.binary_convert_to_flag
    cli.binary_convert_canonical PROPERTIES FIXTURES_SETUP cli_binary)
  vac_cli_test(binary_validate_plain EXIT 0 MATCH "plain.vacb: valid" COMMAND $<TARGET_FILE:vac-validate> ${BIN}/plain.vacb)
  vac_cli_test(binary_validate_zlib EXIT 0 MATCH "zlib.vacb: valid" COMMAND $<TARGET_FILE:vac-validate> ${BIN}/zlib.vacb)
  vac_cli_test(binary_detected_by_content EXIT 0 MATCH "named-xml.vac: valid"
    COMMAND $<TARGET_FILE:vac-validate> ${BIN}/named-xml.vac)
  vac_cli_test(binary_to_xml EXIT 0 COMMAND $<TARGET_FILE:vac-convert> ${BIN}/zlib.vacb ${BIN}/back.vac)
  set_tests_properties(cli.binary_validate_plain cli.binary_validate_zlib cli.binary_detected_by_content
    cli.binary_to_xml PROPERTIES FIXTURES_REQUIRED cli_binary)
  set_tests_properties(cli.binary_to_xml PROPERTIES FIXTURES_SETUP cli_binary_back)
  vac_cli_test(binary_to_xml_identical EXIT 0
    COMMAND ${CMAKE_COMMAND} -E compare_files ${BIN}/back.vac ${BIN}/canonical.vac)
  set_tests_properties(cli.binary_to_xml_identical PROPERTIES FIXTURES_REQUIRED "cli_binary;cli_binary_back")
  vac_cli_test(binary_validate_bad_checksum EXIT 2 MATCH "@20: fatal BAD_CHECKSUM"
    COMMAND $<TARGET_FILE:vac-validate> ${CONF}/binary/invalid/BAD_CHECKSUM/flipped-bit.vacb)
  vac_cli_test(binary_validate_json EXIT 2 MATCH "\"code\": \"LENGTH_BEYOND_FILE\""
    COMMAND $<TARGET_FILE:vac-validate> --format json ${CONF}/binary/invalid/LENGTH_BEYOND_FILE/payload-cut.vacb)
  # The text line of a binary diagnostic (spec 9.2.2): FILE:@OFFSET: SEVERITY CODE: PATH: MESSAGE.
  vac_cli_test(binary_text_line EXIT 1 MATCH "layer-name-not-utf8.vacb:@40: error BAD_STRING: /layers\\[0\\]/name: "
    COMMAND $<TARGET_FILE:vac-validate> ${CONF}/invalid/BAD_STRING/layer-name-not-utf8.vacb)
  vac_cli_test(binary_compress_needs_binary EXIT 2 MATCH "--compress applies to the binary encoding"
    COMMAND $<TARGET_FILE:vac-convert> --compress zlib ${SRC} ${BIN}/never.vac)
  # The time index (spec 10.9): written on request, read by every reader as the same document.
  vac_cli_test(binary_convert_time_index EXIT 0 COMMAND $<TARGET_FILE:vac-convert> --time-index ${SRC} ${BIN}/indexed.vacb)
  set_tests_properties(cli.binary_convert_time_index PROPERTIES FIXTURES_SETUP cli_binary_indexed)
  vac_cli_test(binary_validate_time_index EXIT 0 MATCH "indexed.vacb: valid"
    COMMAND $<TARGET_FILE:vac-validate> ${BIN}/indexed.vacb)
  set_tests_properties(cli.binary_validate_time_index PROPERTIES FIXTURES_REQUIRED cli_binary_indexed)
  vac_cli_test(binary_time_index_not_compressed EXIT 2 MATCH "--time-index applies to the uncompressed binary"
    COMMAND $<TARGET_FILE:vac-convert> --time-index --compress zlib ${SRC} ${BIN}/never.vacb)
  # --threads: the bytes do not depend on it (WriteOptions::threads).
  vac_cli_test(binary_convert_threads EXIT 0 COMMAND $<TARGET_FILE:vac-convert> --threads 3 ${SRC} ${BIN}/threads.vacb)
  set_tests_properties(cli.binary_convert_threads PROPERTIES FIXTURES_SETUP cli_binary_threads)
  vac_cli_test(binary_threads_same_bytes EXIT 0
    COMMAND ${CMAKE_COMMAND} -E compare_files ${BIN}/threads.vacb ${BIN}/plain.vacb)
  set_tests_properties(cli.binary_threads_same_bytes PROPERTIES FIXTURES_REQUIRED "cli_binary;cli_binary_threads")
  vac_cli_test(convert_threads_bad EXIT 2 MATCH "--threads needs an integer in 0..1024"
    COMMAND $<TARGET_FILE:vac-convert> --threads -1 ${SRC} ${BIN}/never.vacb)
endif()

# VPaint .vec import and export (issue 7, spec/interop-vpaint.md).
set(VPAINT ${VAC_SHARED_DIR}/data/vpaint)  # tests/CMakeLists.txt finds it
if(EXISTS ${VPAINT}/1.6/torus.vec AND TARGET vac_vpaint)
  vac_cli_test(vpaint_validate_vec EXIT 0 MATCH "torus.vec: valid"
    COMMAND $<TARGET_FILE:vac-validate> ${VPAINT}/1.0/torus.vec)
  vac_cli_test(vpaint_import EXIT 0
    COMMAND $<TARGET_FILE:vac-convert> ${VPAINT}/1.6/torus.vec ${CMAKE_CURRENT_BINARY_DIR}/torus-from-vec.vac)
  vac_cli_test(vpaint_export EXIT 0
    COMMAND $<TARGET_FILE:vac-convert> ${CONF}/valid/inbetween-cells.vac ${CMAKE_CURRENT_BINARY_DIR}/inbetween-cells.vec)
  vac_cli_test(vpaint_export_refuses EXIT 2 MATCH "winding rules other than even-odd"
    COMMAND $<TARGET_FILE:vac-convert> --to vec ${CONF}/valid/key-cells.vac ${CMAKE_CURRENT_BINARY_DIR}/never-written.vec)
  vac_cli_test(vpaint_invalid EXIT 1 MATCH "empty-cycle.vec:9:28: error VEC_EMPTY_LIST"
    COMMAND $<TARGET_FILE:vac-validate> ${CONF}/vpaint/invalid/empty-cycle.vec)
endif()

# vac-view, the HTML report, the animated SVG and batch options (spec B).
vac_cli_test(view_help EXIT 0 MATCH "usage: vac-view"
  COMMAND $<TARGET_FILE:vac-view> --help)
vac_cli_test(view_needs_output EXIT 2 MATCH "-o OUT.html is required"
  COMMAND $<TARGET_FILE:vac-view> ${CONF}/valid/key-cells.vac)
vac_cli_test(view_missing_file EXIT 2 MATCH "IO_ERROR"
  COMMAND $<TARGET_FILE:vac-view> ${DATA}/does-not-exist.vac -o ${CMAKE_CURRENT_BINARY_DIR}/missing.html)
vac_cli_test(view_writes EXIT 0 MATCH "bytes, [0-9]+ frames"
  COMMAND $<TARGET_FILE:vac-view> ${CONF}/valid/key-cells.vac -o ${CMAKE_CURRENT_BINARY_DIR}/key-cells.html --stats)
vac_cli_test(validate_html_needs_output EXIT 2 MATCH "--format html needs -o"
  COMMAND $<TARGET_FILE:vac-validate> --format html ${CONF}/valid/key-cells.vac)
vac_cli_test(validate_bad_jobs EXIT 2 MATCH "--jobs needs an integer"
  COMMAND $<TARGET_FILE:vac-validate> --jobs 0 ${CONF}/valid/key-cells.vac)
vac_cli_test(validate_bad_threads EXIT 2 MATCH "--threads needs an integer"
  COMMAND $<TARGET_FILE:vac-validate> --threads -1 ${CONF}/valid/key-cells.vac)
vac_cli_test(slice_bad_shard EXIT 2 MATCH "--shard needs I/N"
  COMMAND $<TARGET_FILE:vac-slice> ${CONF}/valid/key-cells.vac --frames 0:3 --shard 2/2 -o f_%d.svg)
vac_cli_test(convert_animated_svg EXIT 0 MATCH ""
  COMMAND $<TARGET_FILE:vac-convert> ${CONF}/valid/key-cells.vac ${CMAKE_CURRENT_BINARY_DIR}/key-cells.anim.svg)
vac_cli_test(convert_many_needs_dir EXIT 2 MATCH "many files need -d DIR"
  COMMAND $<TARGET_FILE:vac-convert> a.vac b.vac c.vac)
# 6.12 and 6.14.1: finite positions whose evaluation overflows are invalid (exit 1); sliced
# anyway, the cell is left out and reported (exit 1), and no 'nan' is written.
vac_cli_test(slice_overflow_invalid EXIT 1 MATCH "EVALUATION_OVERFLOW|has errors"
  COMMAND $<TARGET_FILE:vac-slice> ${CONF}/invalid/EVALUATION_OVERFLOW/tangent.vac --time 0.5)
vac_cli_test(slice_overflow_left_out EXIT 1 MATCH "cell 3 left out: the evaluation gives a number that is not finite"
  COMMAND $<TARGET_FILE:vac-slice> --no-validate ${CONF}/invalid/EVALUATION_OVERFLOW/tangent.vac --time 0.5)
