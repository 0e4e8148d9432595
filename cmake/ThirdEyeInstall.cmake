include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_te_mods GLOBAL PROPERTY TE_MODULES)
install(TARGETS ${_te_mods} te_thirdeye EXPORT ThirdEyeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/thirdeye DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ThirdEyeTargets NAMESPACE thirdeye:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ThirdEye)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ThirdEyeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ThirdEyeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ThirdEye)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ThirdEyeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ThirdEyeConfig.cmake ${PROJECT_BINARY_DIR}/ThirdEyeConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/ThirdEyeDependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ThirdEye)
