# SPDX-License-Identifier: MIT
# Checks on the project's files themselves: the licence-line script and the export markers
# of the public headers.
add_test(NAME packaging.spdx_script
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/spdx.sh
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/spdx-test -P ${CMAKE_CURRENT_SOURCE_DIR}/spdx_test.cmake)
add_test(NAME packaging.api_markers
  COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include/vac
    -P ${CMAKE_CURRENT_SOURCE_DIR}/api_markers_test.cmake)
set_tests_properties(packaging.spdx_script packaging.api_markers PROPERTIES LABELS packaging)
