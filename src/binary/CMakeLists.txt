# SPDX-License-Identifier: MIT
# vac::binary: the binary encoding (spec 10). The Protobuf code is generated from
# spec/vac.proto into the build tree at build time (never committed).
set(VAC_PROTO ${PROJECT_SOURCE_DIR}/spec/vac.proto)
set(VAC_PROTO_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(VAC_PROTO_SOURCES ${VAC_PROTO_DIR}/vac.pb.cc ${VAC_PROTO_DIR}/vac.pb.h)
# (protoc is called directly: CMake 3.25's protobuf_generate misplaces outputs of a .proto
# that lives outside the current source directory.)
add_custom_command(OUTPUT ${VAC_PROTO_SOURCES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${VAC_PROTO_DIR}
  COMMAND protobuf::protoc --cpp_out=${VAC_PROTO_DIR} -I${PROJECT_SOURCE_DIR}/spec ${VAC_PROTO}
  DEPENDS ${VAC_PROTO} protobuf::protoc
  COMMENT "Generating C++ from spec/vac.proto" VERBATIM)

vac_add_library(binary
  binary.cpp
  check.cpp
  container.cpp
  crc.cpp
  decimal.cpp
  decode.cpp
  deltas.cpp
  encode.cpp
  range_reader.cpp
  time_index.cpp
  view.cpp
  wire.cpp)
target_sources(vac_binary PRIVATE ${VAC_PROTO_SOURCES})
target_link_libraries(vac_binary PUBLIC vac_core PRIVATE vac_util protobuf::libprotobuf ZLIB::ZLIB pugixml::pugixml)
target_include_directories(vac_binary PRIVATE ${VAC_PROTO_DIR})
# Our warnings are for our own sources: the generated code is not ours.
set_source_files_properties(${VAC_PROTO_DIR}/vac.pb.cc PROPERTIES COMPILE_OPTIONS "-w")
# Where the generated vac.pb.h is, for tests and benchmarks that parse payloads directly.
set(VAC_BINARY_PROTO_DIR ${VAC_PROTO_DIR} CACHE INTERNAL "")
