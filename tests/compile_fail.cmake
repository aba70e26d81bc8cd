# SPDX-License-Identifier: MIT
# Compile-failure tests: constructors that would bind a temporary are deleted. Each case of
# compile_fail/lifetimes.cpp must fail to compile on a temporary, naming a deleted function,
# and compile on an lvalue (so the test can fail: a missing `= delete` makes the first one
# compile). Syntax checks only: a few seconds in all.
set(_vac_cf_cases "1:Evaluator" "2:DocumentEvaluator" "3:FrameBuilder" "4:LayerBuilder-Document" "5:LayerBuilder-Layer")
foreach(c IN LISTS _vac_cf_cases)
  string(REPLACE ":" ";" parts ${c})
  list(GET parts 0 n)
  list(GET parts 1 name)
  foreach(mode rvalue lvalue)
    add_test(NAME compile_fail.${name}.${mode}
      COMMAND ${CMAKE_COMMAND}
        -DCOMPILER=${CMAKE_CXX_COMPILER}
        -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/lifetimes.cpp
        "-DINCLUDES=${PROJECT_SOURCE_DIR}/include;${PROJECT_BINARY_DIR}/include"
        -DCASE=${n} -DMODE=${mode}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compile_fail.cmake)
    set_tests_properties(compile_fail.${name}.${mode} PROPERTIES LABELS api TIMEOUT 120)
  endforeach()
endforeach()
