# SPDX-License-Identifier: MIT
# Fuzz targets (fuzz/README.md). Each fuzz/fuzz_<name>.cpp defines LLVMFuzzerTestOneInput and
# is linked either with clang's libFuzzer (VAC_FUZZ_LIBFUZZER=ON) or, with any compiler, with
# replay_main.cpp, which runs the seed corpus and fuzz/regressions/<name>/ once as a CTest test.
option(VAC_FUZZ_LIBFUZZER "Link the fuzz targets with libFuzzer (clang only; instruments the libraries)" OFF)

if(VAC_FUZZ_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VAC_FUZZ_LIBFUZZER needs clang (configure with CC=clang CXX=clang++)")
  endif()
  # The libraries get coverage and comparison hooks; the targets link the fuzzer runtime.
  # ASan and UBSan come with them unless the build already has VAC_SANITIZE.
  set(_vac_fuzz_flags -fsanitize=fuzzer-no-link)
  if(NOT VAC_SANITIZE)
    list(APPEND _vac_fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  endif()
  foreach(lib IN LISTS VAC_LIBRARIES ITEMS vac_util)
    target_compile_options(${lib} PRIVATE ${_vac_fuzz_flags})
  endforeach()
endif()

add_library(vac_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(vac_fuzz_support PUBLIC vac::vac)
if(TARGET vac_binary)
  target_compile_definitions(vac_fuzz_support PRIVATE VAC_FUZZ_HAVE_BINARY=1)
endif()
vac_set_warnings(vac_fuzz_support)
vac_set_sanitizers(vac_fuzz_support)
if(VAC_FUZZ_LIBFUZZER)
  target_compile_options(vac_fuzz_support PRIVATE ${_vac_fuzz_flags})
  target_link_options(vac_fuzz_support PUBLIC -fsanitize=address,undefined)
endif()

# Seeds from the conformance files (and VPaint's own files when present): CTest fixture.
add_executable(vac_fuzz_seeds make_seeds.cpp)
target_link_libraries(vac_fuzz_seeds PRIVATE vac_fuzz_support)
vac_set_warnings(vac_fuzz_seeds)
vac_set_sanitizers(vac_fuzz_seeds)
if(TARGET vac_binary)
  target_compile_definitions(vac_fuzz_seeds PRIVATE VAC_FUZZ_HAVE_BINARY=1)
endif()
set(VAC_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(VAC_FUZZ_INPUTS ${PROJECT_SOURCE_DIR}/conformance ${PROJECT_SOURCE_DIR}/tests/data)
if(IS_DIRECTORY ${VAC_SHARED_DIR}/data/vpaint)
  list(APPEND VAC_FUZZ_INPUTS ${VAC_SHARED_DIR}/data/vpaint)
endif()

if(VAC_BUILD_TESTS)
  add_test(NAME fuzz.seeds COMMAND vac_fuzz_seeds ${VAC_FUZZ_SEEDS} ${VAC_FUZZ_INPUTS})
  set_tests_properties(fuzz.seeds PROPERTIES FIXTURES_SETUP vac_fuzz_seeds LABELS fuzz)
endif()

# vac_add_fuzzer(NAME [DICT file]): the target fuzz_NAME from fuzz_NAME.cpp.
function(vac_add_fuzzer name)
  cmake_parse_arguments(F "" "DICT" "" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp)
  target_link_libraries(${target} PRIVATE vac_fuzz_support)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  vac_set_warnings(${target})
  vac_set_sanitizers(${target})
  if(VAC_FUZZ_LIBFUZZER)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    if(VAC_BUILD_TESTS)
      add_test(NAME fuzz.replay.${name}
        COMMAND ${target} ${VAC_FUZZ_SEEDS}/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      set_tests_properties(fuzz.replay.${name} PROPERTIES FIXTURES_REQUIRED vac_fuzz_seeds LABELS fuzz TIMEOUT 600)
    endif()
  endif()
  set_property(GLOBAL APPEND PROPERTY VAC_FUZZ_TARGETS ${name})
endfunction()

vac_add_fuzzer(xml)
# fuzz_xml reads through the reader's internal piece size (src/xml/read_pieces.hpp).
target_include_directories(fuzz_xml PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_xml PRIVATE vac_xml)
vac_add_fuzzer(roundtrip)
if(TARGET vac_binary)
  vac_add_fuzzer(binary)
  vac_add_fuzzer(extreme)
  vac_add_fuzzer(time_index)
endif()
if(TARGET vac_vpaint)
  vac_add_fuzzer(vec)
endif()

# The XML parse stage against libxml2 (an independent XML 1.0 processor), when it is there.
find_package(LibXml2 QUIET)
if(LibXml2_FOUND)
  vac_add_fuzzer(xml_differential)
  target_sources(fuzz_xml_differential PRIVATE xml_differential.cpp)
  target_include_directories(fuzz_xml_differential PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_xml_differential PRIVATE vac_xml vac_util LibXml2::LibXml2 pugixml::pugixml)
endif()

# The list of targets this build has, for scripts/fuzz.sh.
get_property(_vac_fuzz_targets GLOBAL PROPERTY VAC_FUZZ_TARGETS)
string(REPLACE ";" "\n" _vac_fuzz_list "${_vac_fuzz_targets}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${_vac_fuzz_list}\n")
