# SPDX-License-Identifier: MIT
# The Python package `vac` (pybind11): the extension vac._vac and the pure-Python files, laid
# out as an importable package in ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH for the tests), and
# installed into site-packages by `pip install .` (setup.py) or by the `python` install
# component (VAC_PYTHON_INSTALL_DIR).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (it doubles the build time for nothing measurable here).
pybind11_add_module(vac_python MODULE NO_EXTRAS
  src/build.cpp
  src/document.cpp
  src/eval.cpp
  src/io.cpp
  src/module.cpp
  src/state.cpp
  src/values.cpp)
target_link_libraries(vac_python PRIVATE vac_io)
# The module exports only its init function: libvac's symbols stay inside it (no interposition,
# no clash with another libvac loaded in the same process).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(vac_python PRIVATE -Wl,--exclude-libs,ALL)
endif()
vac_set_warnings(vac_python)
set(_vac_pkg ${CMAKE_CURRENT_BINARY_DIR}/vac)
set_target_properties(vac_python PROPERTIES OUTPUT_NAME _vac LIBRARY_OUTPUT_DIRECTORY ${_vac_pkg})

set(VAC_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(f IN LISTS VAC_PYTHON_FILES)
  configure_file(vac/${f} ${_vac_pkg}/${f} COPYONLY)
endforeach()

set(VAC_PYTHON_INSTALL_DIR "" CACHE PATH
  "Where the `python` install component puts the package vac (e.g. a site-packages folder)")
if(VAC_PYTHON_INSTALL_DIR)
  install(TARGETS vac_python LIBRARY DESTINATION ${VAC_PYTHON_INSTALL_DIR}/vac COMPONENT python)
  list(TRANSFORM VAC_PYTHON_FILES PREPEND vac/)
  install(FILES ${VAC_PYTHON_FILES} DESTINATION ${VAC_PYTHON_INSTALL_DIR}/vac COMPONENT python)
endif()

if(VAC_BUILD_TESTS AND TARGET vac-slice)
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
      --tools $<TARGET_FILE_DIR:vac-slice> --conformance ${PROJECT_SOURCE_DIR}/conformance
      --examples ${PROJECT_SOURCE_DIR}/examples/python --shared ${VAC_SHARED_DIR})
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 300 LABELS python)
endif()
