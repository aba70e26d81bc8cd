# vac_binary: the binary encoding (spec 10). The Protobuf code is generated from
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

file(GLOB VAC_BINARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vac_binary ${VAC_BINARY_SOURCES} ${VAC_PROTO_SOURCES})
add_library(vac::binary ALIAS vac_binary)
target_link_libraries(vac_binary PUBLIC vac_core PRIVATE protobuf::libprotobuf ZLIB::ZLIB pugixml::pugixml)
target_include_directories(vac_binary PRIVATE ${PROJECT_SOURCE_DIR}/src ${VAC_PROTO_DIR})
vac_set_warnings(vac_binary)
# Our warnings are for our own sources: the generated code is not ours.
set_source_files_properties(${VAC_PROTO_DIR}/vac.pb.cc PROPERTIES COMPILE_OPTIONS "-w")
set_target_properties(vac_binary PROPERTIES EXPORT_NAME binary OUTPUT_NAME vac_binary)
# Where the generated vac.pb.h is, for tests and benchmarks that parse payloads directly.
set(VAC_BINARY_PROTO_DIR ${VAC_PROTO_DIR} CACHE INTERNAL "")
