# SPDX-License-Identifier: MIT
# The API reference builds without a single Doxygen warning (scripts/doxygen.sh): every public
# declaration is documented. About two seconds; skipped when doxygen is not installed.
add_test(NAME docs.reference
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/doxygen.sh ${CMAKE_CURRENT_BINARY_DIR}/docs)
set_tests_properties(docs.reference PROPERTIES SKIP_RETURN_CODE 77 LABELS docs TIMEOUT 120)
