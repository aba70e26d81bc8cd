# SPDX-License-Identifier: MIT
# scripts/spdx.sh on a scratch tree: --check lists the files without the licence line and
# fails, --fix adds it (after a shebang, keeping the file mode), then --check passes.
#   cmake -DSCRIPT=scripts/spdx.sh -DWORK_DIR=... -P spdx_test.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(WRITE ${WORK_DIR}/src/a.cpp "int a();\n")
file(WRITE ${WORK_DIR}/run.sh "#!/bin/sh\necho hi\n")
file(WRITE ${WORK_DIR}/CMakeLists.txt "# SPDX-License-Identifier: MIT\nproject(x)\n")
file(WRITE ${WORK_DIR}/notes.md "not a source file\n")
file(WRITE ${WORK_DIR}/conformance/valid/x.vac "<vac/>\n")
file(CHMOD ${WORK_DIR}/run.sh PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

execute_process(COMMAND bash ${SCRIPT} --check ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_QUIET)
if(NOT rc EQUAL 1 OR NOT out STREQUAL "run.sh\nsrc/a.cpp\n")
  message(FATAL_ERROR "--check: exit 1 and the two files expected, got ${rc}:\n${out}")
endif()
execute_process(COMMAND bash ${SCRIPT} --fix ${WORK_DIR} RESULT_VARIABLE rc)
file(READ ${WORK_DIR}/src/a.cpp a)
file(READ ${WORK_DIR}/run.sh sh)
file(READ ${WORK_DIR}/notes.md md)
if(rc OR NOT a STREQUAL "// SPDX-License-Identifier: MIT\nint a();\n"
   OR NOT sh STREQUAL "#!/bin/sh\n# SPDX-License-Identifier: MIT\necho hi\n"
   OR NOT md STREQUAL "not a source file\n")
  message(FATAL_ERROR "--fix (${rc}) wrote:\n${a}\n${sh}\n${md}")
endif()
execute_process(COMMAND test -x ${WORK_DIR}/run.sh RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "--fix lost the executable bit of run.sh")
endif()
execute_process(COMMAND bash ${SCRIPT} --check ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(rc OR NOT out STREQUAL "")
  message(FATAL_ERROR "--check after --fix: exit 0 and no file expected, got ${rc}:\n${out}")
endif()
