# SPDX-License-Identifier: MIT
# How every libvac target is made: the libraries' usage requirements (C++17, include
# directories), shared-library settings, sanitizer flags, and the check that every source
# file is listed in CMake (sources are listed by hand, never globbed).
include(CheckLinkerFlag)

# The linker keeps only vac:: symbols exported (hidden visibility does the rest; this also
# hides standard-library template instances over libvac types that the compiler would
# otherwise export).
set(VAC_EXPORT_MAP ${CMAKE_CURRENT_LIST_DIR}/vac-exports.map)
if(BUILD_SHARED_LIBS)
  check_linker_flag(CXX "-Wl,--version-script=${VAC_EXPORT_MAP}" VAC_HAVE_VERSION_SCRIPT)
  check_linker_flag(CXX "-Wl,--no-undefined" VAC_HAVE_NO_UNDEFINED)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer for one target (VAC_SANITIZE). A library
# passes the link flags on to whatever links it, so an installed sanitized build still links.
function(vac_set_sanitizers target)
  if(NOT VAC_SANITIZE)
    return()
  endif()
  target_compile_options(${target} PRIVATE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  get_target_property(type ${target} TYPE)
  if(type MATCHES "LIBRARY")
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  else()
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# vac_add_library(COMPONENT SOURCES...): the library vac_COMPONENT, imported by consumers
# as vac::COMPONENT. Sources are paths relative to the calling directory.
# vac_add_library(util INTERNAL SOURCES...): vac_util, the internal code that several
# libraries use. It is static and linked privately into each of them, so that in a shared
# build every library has its own hidden copy and exports no internal symbol (it must hold
# no mutable global state). It is installed only with static libraries, which need it.
function(vac_add_library component)
  set(target vac_${component})
  set(sources ${ARGN})
  set(internal OFF)
  if(sources MATCHES "^INTERNAL;")
    list(POP_FRONT sources)
    set(internal ON)
    add_library(${target} STATIC ${sources})
  else()
    add_library(${target} ${sources})
    add_library(vac::${component} ALIAS ${target})
    set_property(GLOBAL APPEND PROPERTY VAC_COMPONENTS ${component})
  endif()
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target}
    PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${component}
    OUTPUT_NAME vac_${component}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${VAC_SOVERSION}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    # No <target>_EXPORTS macro (export.hpp needs none), so that a shared build compiles
    # exactly as a static one does and ccache serves it the same objects.
    DEFINE_SYMBOL ""
    # Windows has no visibility attribute: there every symbol of a DLL is exported.
    WINDOWS_EXPORT_ALL_SYMBOLS ON)
  if(BUILD_SHARED_LIBS AND NOT internal)
    if(VAC_HAVE_VERSION_SCRIPT)
      target_link_options(${target} PRIVATE "-Wl,--version-script=${VAC_EXPORT_MAP}")
      set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${VAC_EXPORT_MAP})
    endif()
    # An internal symbol another library needs is a link error here, not in the consumer:
    # such code belongs in vac_util (src/util/).
    if(VAC_HAVE_NO_UNDEFINED AND NOT VAC_SANITIZE)
      target_link_options(${target} PRIVATE "-Wl,--no-undefined")
    endif()
  endif()
  vac_set_warnings(${target})
  vac_set_sanitizers(${target})
  foreach(src IN LISTS sources)
    get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    set_property(GLOBAL APPEND PROPERTY VAC_LISTED_SOURCES ${abs})
  endforeach()
endfunction()

# Fails the configuration when a file matching PATTERN (a glob under the source tree) is
# in none of the LISTED paths: a new source file must be added to its list by hand.
function(vac_check_listed pattern)
  file(GLOB_RECURSE found RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/${pattern})
  set(missing)
  foreach(f IN LISTS found)
    if(NOT ${PROJECT_SOURCE_DIR}/${f} IN_LIST ARGN)
      list(APPEND missing ${f})
    endif()
  endforeach()
  if(missing)
    string(REPLACE ";" "\n  " missing "${missing}")
    message(FATAL_ERROR "source files listed in no CMakeLists.txt (add each to its list):\n  ${missing}")
  endif()
endfunction()
