# SPDX-License-Identifier: MIT
# Install rules and the exported package. Each library is one component with its own
# export set, so that a third-party project can
#   find_package(vac REQUIRED)                  # every component, and vac::vac (everything)
#   find_package(vac REQUIRED COMPONENTS xml)   # vac::xml and vac::core only
# and one pkg-config file per component (vac-core.pc, vac-xml.pc, ...) plus vac.pc.
include(CMakePackageConfigHelpers)

set(VAC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vac)
set(VAC_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
get_property(VAC_COMPONENTS GLOBAL PROPERTY VAC_COMPONENTS)

# The third-party libraries a component may link privately: CMake package and pkg-config
# module. Needed by a consumer only when the libraries are static.
set(_vac_third_party
  pugixml::pugixml pugixml pugixml
  ZLIB::ZLIB ZLIB zlib)

# The pkg-config files are relocatable: the prefix is found from where the file is.
if(IS_ABSOLUTE ${CMAKE_INSTALL_LIBDIR})
  set(VAC_PC_PREFIX ${CMAKE_INSTALL_PREFIX})
else()
  file(RELATIVE_PATH _rel /${VAC_PKGCONFIG_DIR} /)
  string(REGEX REPLACE "/$" "" _rel "${_rel}")
  set(VAC_PC_PREFIX "\${pcfiledir}/${_rel}")
endif()

set(VAC_CONFIG_COMPONENT_TABLE "")
foreach(component IN LISTS VAC_COMPONENTS)
  set(target vac_${component})
  set(targets ${target})
  if(component STREQUAL "core" AND NOT BUILD_SHARED_LIBS)
    list(APPEND targets vac_util)  # the static libraries link it
  endif()
  install(TARGETS ${targets} EXPORT vac-${component}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT vac-${component}-targets NAMESPACE vac:: DESTINATION ${VAC_CMAKE_DIR})

  # What the component needs, from its link libraries: other components, and third-party
  # packages (pkg-config: in Requires for a static library, Requires.private for a shared one).
  get_target_property(links ${target} LINK_LIBRARIES)
  if(NOT links)
    set(links)
  endif()
  set(needs_components)
  set(needs_packages)
  set(pc_requires)
  set(pc_third_party)
  foreach(lib IN LISTS links)
    if(lib STREQUAL "vac_util")
      continue()  # installed with vac-core, whose pkg-config file links it
    elseif(lib MATCHES "^vac_(.*)$")
      list(APPEND needs_components ${CMAKE_MATCH_1})
      list(APPEND pc_requires vac-${CMAKE_MATCH_1})
    else()
      list(FIND _vac_third_party ${lib} i)
      if(i LESS 0)
        message(FATAL_ERROR "${target} links ${lib}: add it to _vac_third_party in ${CMAKE_CURRENT_LIST_FILE}")
      endif()
      math(EXPR ip "${i} + 1")
      math(EXPR im "${i} + 2")
      list(GET _vac_third_party ${ip} package)
      list(GET _vac_third_party ${im} module)
      list(APPEND needs_packages ${package})
      list(APPEND pc_third_party ${module})
    endif()
  endforeach()
  string(APPEND VAC_CONFIG_COMPONENT_TABLE
    "set(_vac_${component}_components ${needs_components})\n"
    "set(_vac_${component}_packages ${needs_packages})\n")

  set(VAC_PC_NAME vac-${component})
  set(VAC_PC_DESCRIPTION "${PROJECT_DESCRIPTION}: the ${component} library")
  set(VAC_PC_LIBS "-L\${libdir} -l${target}")
  if(component STREQUAL "core" AND NOT BUILD_SHARED_LIBS)
    string(APPEND VAC_PC_LIBS " -lvac_util")
  endif()
  if(BUILD_SHARED_LIBS)
    set(VAC_PC_REQUIRES_PRIVATE ${pc_third_party})
  else()
    list(APPEND pc_requires ${pc_third_party})
    set(VAC_PC_REQUIRES_PRIVATE)
  endif()
  list(REMOVE_DUPLICATES pc_requires)
  string(REPLACE ";" " " VAC_PC_REQUIRES "${pc_requires}")
  string(REPLACE ";" " " VAC_PC_REQUIRES_PRIVATE "${VAC_PC_REQUIRES_PRIVATE}")
  configure_file(cmake/vac.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/vac-${component}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/vac-${component}.pc DESTINATION ${VAC_PKGCONFIG_DIR})
endforeach()

# vac::vac and vac.pc: everything.
install(TARGETS vac EXPORT vac-targets)
install(EXPORT vac-targets NAMESPACE vac:: DESTINATION ${VAC_CMAKE_DIR})
set(VAC_PC_NAME vac)
set(VAC_PC_DESCRIPTION "${PROJECT_DESCRIPTION}: every library")
set(VAC_PC_LIBS "")
set(VAC_PC_REQUIRES_PRIVATE "")
set(_all ${VAC_COMPONENTS})
list(REVERSE _all)
list(TRANSFORM _all PREPEND vac-)
string(REPLACE ";" " " VAC_PC_REQUIRES "${_all}")
configure_file(cmake/vac.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/vac.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/vac.pc DESTINATION ${VAC_PKGCONFIG_DIR})

install(DIRECTORY include/vac DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.def")
install(FILES ${PROJECT_BINARY_DIR}/include/vac/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vac)

set(VAC_CONFIG_SHARED ${BUILD_SHARED_LIBS})
if(NOT VAC_CONFIG_SHARED)
  set(VAC_CONFIG_SHARED OFF)
endif()
configure_package_config_file(cmake/vacConfig.cmake.in ${PROJECT_BINARY_DIR}/vacConfig.cmake
  INSTALL_DESTINATION ${VAC_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vacConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vacConfig.cmake ${PROJECT_BINARY_DIR}/vacConfigVersion.cmake
  DESTINATION ${VAC_CMAKE_DIR})

# The licence, the format specification and the project's notes, for whoever gets the package.
install(FILES LICENSE README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY spec/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/spec)
