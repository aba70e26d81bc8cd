# SPDX-License-Identifier: MIT
# The conformance suite (conformance/manifest.json) run on our vac-validate at every level,
# golden reports included: the runner is the one third parties use. Then the runner's own
# tests, the slice and round-trip runners, and the code catalogue's agreement.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET vac-validate)
  set(VAC_CONF ${PROJECT_SOURCE_DIR}/conformance)
  add_test(NAME conformance.suite
    COMMAND ${Python3_EXECUTABLE} ${VAC_CONF}/run_conformance.py --level reference
      -- $<TARGET_FILE:vac-validate> --format json)
  set_tests_properties(conformance.suite PROPERTIES LABELS conformance TIMEOUT 300)
  add_test(NAME conformance.slices
    COMMAND ${Python3_EXECUTABLE} ${VAC_CONF}/run_slices.py
      -- $<TARGET_FILE:vac-slice> {file} --time {time} -o {out})
  add_test(NAME conformance.roundtrip
    COMMAND ${Python3_EXECUTABLE} ${VAC_CONF}/run_roundtrip.py --level reference -- $<TARGET_FILE:vac-convert>)
  add_test(NAME conformance.runners COMMAND ${Python3_EXECUTABLE} ${VAC_CONF}/tools/test_runners.py)
  set_tests_properties(conformance.runners PROPERTIES ENVIRONMENT
    "VAC_VALIDATE=$<TARGET_FILE:vac-validate>;VAC_SLICE=$<TARGET_FILE:vac-slice>;VAC_CONVERT=$<TARGET_FILE:vac-convert>")
  set_tests_properties(conformance.slices conformance.roundtrip conformance.runners PROPERTIES
    LABELS conformance TIMEOUT 900)
  add_test(NAME conformance.codes_json
    COMMAND ${Python3_EXECUTABLE} ${VAC_CONF}/tools/codes_json.py --check)
  set_tests_properties(conformance.codes_json PROPERTIES LABELS conformance)
endif()
