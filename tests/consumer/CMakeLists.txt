# A third-party project: it only knows the installed package.
cmake_minimum_required(VERSION 3.20)
project(vac_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(vac 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vac::vac)
