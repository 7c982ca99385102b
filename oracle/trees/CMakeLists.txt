# The oracle's brute-force reference for tree queries (include/celldda_oracle_trees/): the
# oracle's exact traversal filtered through OpenVDB. Header-only; built when OpenVDB is found.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB QUIET)
if(NOT OpenVDB_FOUND)
  return()
endif()
add_library(celldda_oracle_trees INTERFACE)
target_include_directories(celldda_oracle_trees INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(celldda_oracle_trees INTERFACE celldda_oracle OpenVDB::openvdb)
