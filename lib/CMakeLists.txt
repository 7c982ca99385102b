# The header-only core: no dependencies beyond the C++17 standard library.
include(GNUInstallDirs)
add_library(celldda INTERFACE)
add_library(celldda::celldda ALIAS celldda)
target_compile_features(celldda INTERFACE cxx_std_17)
target_include_directories(celldda INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

if(CELLDDA_INSTALL)

  include(CMakePackageConfigHelpers)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/celldda)
  install(TARGETS celldda EXPORT cellddaTargets)
  install(DIRECTORY include/celldda DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT cellddaTargets NAMESPACE celldda:: DESTINATION ${config_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cellddaConfig.cmake.in
    ${PROJECT_BINARY_DIR}/cellddaConfig.cmake INSTALL_DESTINATION ${config_dir})
  # Header-only: the same package serves 32- and 64-bit consumers.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cellddaConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/cellddaConfig.cmake
    ${PROJECT_BINARY_DIR}/cellddaConfigVersion.cmake DESTINATION ${config_dir})
endif()
