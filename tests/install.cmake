# SPDX-License-Identifier: MIT
# The installed package as a third party uses it (tests/consumer/run.cmake): installed into
# a scratch prefix, then a C++14 CMake project, a CMake project per component, pkg-config
# consumers, the exported symbols of a shared build, and the examples (examples/).
if(NOT VAC_INSTALL OR VAC_SANITIZE)
  return()
endif()
get_property(_vac_components GLOBAL PROPERTY VAC_COMPONENTS)
set(_vac_run ${CMAKE_COMMAND}
  -DVAC_BINARY_DIR=${PROJECT_BINARY_DIR}
  -DVAC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
  -DSHARED=${BUILD_SHARED_LIBS}
  -DCXX=${CMAKE_CXX_COMPILER}
  -DCXX_ID=${CMAKE_CXX_COMPILER_ID}
  -DGENERATOR=${CMAKE_GENERATOR}
  -DLIBDIR=${CMAKE_INSTALL_LIBDIR})
set(_vac_script ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)

add_test(NAME install.prefix COMMAND ${_vac_run} -DSTEP=install -P ${_vac_script})
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP vac_installed LABELS install TIMEOUT 600)

set(_vac_install_tests install.cxx14 install.pkgconfig install.examples install.headers)
add_test(NAME install.cxx14 COMMAND ${_vac_run} -DSTEP=cxx14 -P ${_vac_script})
add_test(NAME install.pkgconfig COMMAND ${_vac_run} -DSTEP=pkgconfig -P ${_vac_script})
add_test(NAME install.examples COMMAND ${_vac_run} -DSTEP=examples -P ${_vac_script})
add_test(NAME install.headers COMMAND ${_vac_run} -DSTEP=headers -P ${_vac_script})
foreach(c IN LISTS _vac_components)
  add_test(NAME install.component.${c} COMMAND ${_vac_run} -DSTEP=component -DCOMPONENT=${c} -P ${_vac_script})
  list(APPEND _vac_install_tests install.component.${c})
endforeach()
if(BUILD_SHARED_LIBS)
  add_test(NAME install.symbols COMMAND ${_vac_run} -DSTEP=symbols -P ${_vac_script})
  list(APPEND _vac_install_tests install.symbols)
endif()
set_tests_properties(${_vac_install_tests} PROPERTIES
  FIXTURES_REQUIRED vac_installed LABELS install TIMEOUT 600)
