# SPDX-License-Identifier: MIT
# vac::binary: the binary encoding (spec 10). It reads and writes the wire bytes itself and
# does not link libprotobuf.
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
target_link_libraries(vac_binary PUBLIC vac_core PRIVATE vac_util ZLIB::ZLIB pugixml::pugixml)

# vac_proto: the code libprotobuf generates from spec/vac.proto, the independent oracle of
# the tests and the reference of the benchmarks (never installed, never linked by a library).
# It is generated into the build tree at build time (never committed). protoc is called
# directly: CMake 3.25's protobuf_generate misplaces outputs of a .proto that lives outside
# the current source directory.
if(Protobuf_FOUND)
  set(VAC_PROTO ${PROJECT_SOURCE_DIR}/spec/vac.proto)
  set(VAC_PROTO_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(VAC_PROTO_SOURCES ${VAC_PROTO_DIR}/vac.pb.cc ${VAC_PROTO_DIR}/vac.pb.h)
  add_custom_command(OUTPUT ${VAC_PROTO_SOURCES}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VAC_PROTO_DIR}
    COMMAND protobuf::protoc --cpp_out=${VAC_PROTO_DIR} -I${PROJECT_SOURCE_DIR}/spec ${VAC_PROTO}
    DEPENDS ${VAC_PROTO} protobuf::protoc
    COMMENT "Generating C++ from spec/vac.proto" VERBATIM)
  add_library(vac_proto STATIC ${VAC_PROTO_SOURCES})
  target_link_libraries(vac_proto PUBLIC protobuf::libprotobuf)
  # Our warnings are for our own sources: the generated code is not ours.
  target_compile_options(vac_proto PRIVATE -w)
  target_include_directories(vac_proto SYSTEM PUBLIC ${VAC_PROTO_DIR})
endif()
