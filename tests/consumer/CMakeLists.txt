# SPDX-License-Identifier: MIT
# A third-party project that only knows the installed package. It asks for C++14: the
# libvac targets require C++17 themselves (target_compile_features), so CMake compiles it
# as C++17 and it builds.
cmake_minimum_required(VERSION 3.20)
project(vac_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 14)
find_package(vac 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vac::vac)
