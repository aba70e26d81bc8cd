# SPDX-License-Identifier: MIT
# A third-party project that asks for one component of the installed package
# (-DCOMPONENT=core|xml|binary|vpaint|svgin|io) and must get exactly what that component needs.
cmake_minimum_required(VERSION 3.20)
project(vac_component_consumer LANGUAGES CXX)
find_package(vac 0.1 REQUIRED COMPONENTS ${COMPONENT})

# Nothing the component does not need is loaded: no other vac component (beyond those it
# links), no vac::vac, no Protobuf (no library links it), and no zlib unless it is the binary
# encoding's.
set(needs_core core xml binary vpaint svgin io)
set(needs_xml xml vpaint io)
set(needs_binary binary io)
set(needs_vpaint vpaint io)
set(needs_svgin svgin io)
set(needs_io io)
foreach(c core xml binary vpaint svgin io)
  if(COMPONENT IN_LIST needs_${c})
    continue()
  endif()
  if(TARGET vac::${c})
    message(FATAL_ERROR "find_package(vac COMPONENTS ${COMPONENT}) also loaded vac::${c}")
  endif()
endforeach()
if(NOT COMPONENT STREQUAL "io" AND TARGET vac::vac)
  message(FATAL_ERROR "find_package(vac COMPONENTS ${COMPONENT}) also loaded vac::vac")
endif()
if(TARGET protobuf::libprotobuf)
  message(FATAL_ERROR "find_package(vac COMPONENTS ${COMPONENT}) needed Protobuf, which no library links")
endif()
if(NOT COMPONENT MATCHES "^(binary|io)$" AND TARGET ZLIB::ZLIB)
  message(FATAL_ERROR "find_package(vac COMPONENTS ${COMPONENT}) needed zlib")
endif()

add_executable(consumer main.cpp)
string(TOUPPER ${COMPONENT} _c)
target_compile_definitions(consumer PRIVATE VAC_CONSUMER_${_c}=1)
target_link_libraries(consumer PRIVATE vac::${COMPONENT})
