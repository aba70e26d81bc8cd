# SPDX-License-Identifier: MIT
# Two small programs on the drawables and the animation builder: a consumer project of its
# own (configure it against an installed libvac: cmake -S examples/render -B build-examples).
cmake_minimum_required(VERSION 3.20)
project(vac_render_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(vac REQUIRED)
add_executable(vac-play importer.cpp)
target_link_libraries(vac-play PRIVATE vac::vac)
add_executable(vac-keyframes exporter.cpp)
target_link_libraries(vac-keyframes PRIVATE vac::vac)
