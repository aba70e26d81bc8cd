# SPDX-License-Identifier: MIT
# Every public header wraps each top-level `namespace vac` block in VAC_API_BEGIN and
# VAC_API_END (include/vac/export.hpp): a block without them is hidden in a shared libvac,
# and a program that calls into it fails to link.
#   cmake -DINCLUDE_DIR=include/vac -P api_markers_test.cmake
file(GLOB headers ${INCLUDE_DIR}/*.hpp ${INCLUDE_DIR}/*.hpp.in)
set(bad)
foreach(h IN LISTS headers)
  file(READ ${h} text)
  string(REGEX MATCHALL "(^|\n)namespace vac {" opened "${text}")
  string(REGEX MATCHALL "VAC_API_BEGIN\nnamespace vac {" begun "${text}")
  string(REGEX MATCHALL "\n}  // namespace vac\nVAC_API_END" ended "${text}")
  list(LENGTH opened n_opened)
  list(LENGTH begun n_begun)
  list(LENGTH ended n_ended)
  if(NOT n_opened EQUAL n_begun OR NOT n_opened EQUAL n_ended)
    get_filename_component(name ${h} NAME)
    list(APPEND bad "${name}: ${n_opened} namespace vac blocks, ${n_begun} VAC_API_BEGIN, ${n_ended} VAC_API_END")
  endif()
endforeach()
if(bad)
  string(REPLACE ";" "\n  " bad "${bad}")
  message(FATAL_ERROR "public headers without export markers:\n  ${bad}")
endif()
list(LENGTH headers n)
message(STATUS "${n} public headers, every namespace vac block exported")
