# SPDX-License-Identifier: MIT
# Benchmarks (Google Benchmark): each bench/<name>_bench.cpp is one program, listed below.
# Built with -DVAC_BUILD_BENCH=ON; never run by CI as a timed test. See bench/README.md.
find_package(benchmark REQUIRED)
find_package(pugixml REQUIRED)  # the bare-parse reference limits
set(VAC_BENCHMARKS binary_bench first_load_bench read_bench slice_bench time_range_bench validate_bench xml_bench)
set(_listed)
foreach(name IN LISTS VAC_BENCHMARKS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vac::vac benchmark::benchmark pugixml::pugixml)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE VAC_SHARED_DIR="${VAC_SHARED_DIR}")
  vac_set_sanitizers(${name})
  list(APPEND _listed ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
endforeach()
vac_check_listed("bench/*_bench.cpp" ${_listed})

# binary_bench also times a bare Protobuf parse and a bare pugixml parse as reference limits.
if(TARGET binary_bench AND TARGET vac_binary)
  target_link_libraries(binary_bench PRIVATE vac_proto pugixml::pugixml ZLIB::ZLIB)
  target_include_directories(binary_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # The write through libprotobuf messages (the tests' oracle) as the reference writer.
  target_sources(binary_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/binary_oracle.cpp)
endif()
