# Benchmarks (Google Benchmark): each bench/<name>_bench.cpp is one program. Built with
# -DVAC_BUILD_BENCH=ON; never run by CI as a timed test. See bench/README.md.
find_package(benchmark REQUIRED)
find_package(pugixml REQUIRED)  # the bare-parse reference limits
file(GLOB VAC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS VAC_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vac::vac benchmark::benchmark pugixml::pugixml)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# binary_bench also times a bare Protobuf parse and a bare pugixml parse as reference limits.
if(TARGET binary_bench AND TARGET vac_binary)
  target_link_libraries(binary_bench PRIVATE protobuf::libprotobuf pugixml::pugixml ZLIB::ZLIB)
  target_include_directories(binary_bench PRIVATE ${VAC_BINARY_PROTO_DIR})
endif()
