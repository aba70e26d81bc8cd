# SPDX-License-Identifier: MIT
# The examples, built against an installed libvac like any third-party project:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/where/libvac/is/installed
#   cmake --build build-examples
cmake_minimum_required(VERSION 3.20)
project(vac_examples LANGUAGES CXX)

find_package(vac 0.1 REQUIRED)

foreach(name importer exporter batch_validator)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vac::vac)
endforeach()

# The drawables and the animation builder (examples/render).
add_subdirectory(render)
