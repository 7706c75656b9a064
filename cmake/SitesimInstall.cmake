# Install the libraries, their public headers and an exported package so that
# another CMake project can `find_package(sitesim)` and link sitesim::activities.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_sitesim_modules GLOBAL PROPERTY SITESIM_MODULES)
install(TARGETS ${_sitesim_modules} sitesim_dep_yaml sitesim_dep_fcl sitesim_dep_dxflib EXPORT sitesimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(module engine planning activities)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(EXPORT sitesimTargets NAMESPACE sitesim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sitesim)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sitesimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sitesimConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sitesim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sitesimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sitesimConfig.cmake ${PROJECT_BINARY_DIR}/sitesimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sitesim)
