# celldda::nanovdb: the NanoVDB tree adapter (include/celldda_nanovdb/), header-only, carrying
# NanoVDB's include directory (libnanovdb-dev is header-only and installs no CMake package).
# Built and installed when NanoVDB is found; the installed package offers it as the component
# `nanovdb` (find_package(celldda CONFIG REQUIRED COMPONENTS nanovdb)).
find_path(NANOVDB_INCLUDE_DIR nanovdb/util/HDDA.h)
if(NOT NANOVDB_INCLUDE_DIR)
  message(STATUS "celldda: NanoVDB not found: no celldda::nanovdb adapter")
  return()
endif()

include(GNUInstallDirs)
add_library(celldda_nanovdb INTERFACE)
add_library(celldda::nanovdb ALIAS celldda_nanovdb)
set_target_properties(celldda_nanovdb PROPERTIES EXPORT_NAME nanovdb)
target_include_directories(celldda_nanovdb INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# NanoVDB's headers as the package finds them again (cellddaNanoVDB.cmake), not this build's path.
target_include_directories(celldda_nanovdb SYSTEM INTERFACE $<BUILD_INTERFACE:${NANOVDB_INCLUDE_DIR}>)
target_link_libraries(celldda_nanovdb INTERFACE celldda::celldda)

if(CELLDDA_INSTALL)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/celldda)
  install(TARGETS celldda_nanovdb EXPORT cellddaNanoVDBTargets)
  install(DIRECTORY include/celldda_nanovdb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT cellddaNanoVDBTargets NAMESPACE celldda:: DESTINATION ${config_dir})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/cellddaNanoVDB.cmake.in
    ${PROJECT_BINARY_DIR}/cellddaNanoVDB.cmake @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/cellddaNanoVDB.cmake DESTINATION ${config_dir})
endif()
