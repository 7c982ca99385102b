# celldda::openvdb: the OpenVDB tree adapter (include/celldda_openvdb/), header-only, carrying
# OpenVDB. Built and installed when OpenVDB is found; the installed package offers it as the
# component `openvdb` (find_package(celldda CONFIG REQUIRED COMPONENTS openvdb)).
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB QUIET)
if(NOT OpenVDB_FOUND)
  message(STATUS "celldda: OpenVDB not found: no celldda::openvdb adapter")
  return()
endif()

include(GNUInstallDirs)
add_library(celldda_openvdb INTERFACE)
add_library(celldda::openvdb ALIAS celldda_openvdb)
set_target_properties(celldda_openvdb PROPERTIES EXPORT_NAME openvdb)
target_include_directories(celldda_openvdb INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(celldda_openvdb INTERFACE celldda::celldda OpenVDB::openvdb)

if(CELLDDA_INSTALL)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/celldda)
  install(TARGETS celldda_openvdb EXPORT cellddaOpenVDBTargets)
  install(DIRECTORY include/celldda_openvdb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT cellddaOpenVDBTargets NAMESPACE celldda:: DESTINATION ${config_dir})
  # Where this build found FindOpenVDB.cmake: the package looks there too.
  set(openvdb_module_dir "")
  foreach(dir ${CMAKE_MODULE_PATH})
    if(EXISTS ${dir}/FindOpenVDB.cmake)
      set(openvdb_module_dir ${dir})
      break()
    endif()
  endforeach()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/cellddaOpenVDB.cmake.in
    ${PROJECT_BINARY_DIR}/cellddaOpenVDB.cmake @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/cellddaOpenVDB.cmake DESTINATION ${config_dir})
endif()
