# Install rules and the exported package, so a third-party project can
#   find_package(vac) and target_link_libraries(app PRIVATE vac::vac).
include(CMakePackageConfigHelpers)

install(TARGETS ${VAC_LIBRARIES} vac EXPORT vac-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/vac DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.def")
install(FILES ${PROJECT_BINARY_DIR}/include/vac/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vac)
install(EXPORT vac-targets NAMESPACE vac:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vac)

set(VAC_CONFIG_BINARY ${VAC_BUILD_BINARY})
configure_package_config_file(cmake/vacConfig.cmake.in ${PROJECT_BINARY_DIR}/vacConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vac)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vacConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vacConfig.cmake ${PROJECT_BINARY_DIR}/vacConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vac)
