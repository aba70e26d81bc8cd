# The conformance suite (conformance/manifest.json) run on our vac-validate, with the golden
# reports checked: the runner is the one third parties use.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET vac-validate)
  add_test(NAME conformance.suite
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/conformance/run_conformance.py --check-golden
      -- $<TARGET_FILE:vac-validate> --format json)
  set_tests_properties(conformance.suite PROPERTIES LABELS conformance TIMEOUT 300)
endif()
