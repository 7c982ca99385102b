# The peers: OpenVDB's math::DDA and NanoVDB's DDA and HDDA behind one adapter
# (include/celldda_peers/node_dda_driver.hpp), each library in its own translation unit.
# Used by the benchmarks (the header-only drivers, inlined), `celldda trace --mode` and the
# gate (the compiled celldda_peers library). Built when both libraries are found.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB QUIET)
# NanoVDB (libnanovdb-dev) is header-only and installs no CMake package.
find_path(NANOVDB_INCLUDE_DIR nanovdb/util/HDDA.h)
if(NOT OpenVDB_FOUND OR NOT NANOVDB_INCLUDE_DIR)
  message(STATUS "celldda: OpenVDB or NanoVDB not found: no peer modes (openvdb-dda, nanovdb-dda, nanovdb-hdda)")
  return()
endif()

# The drivers, for code that includes the libraries itself (the benchmarks).
add_library(celldda_peer_drivers INTERFACE)
target_include_directories(celldda_peer_drivers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(celldda_peer_drivers SYSTEM INTERFACE ${NANOVDB_INCLUDE_DIR})
target_link_libraries(celldda_peer_drivers INTERFACE celldda::celldda OpenVDB::openvdb)

# The compiled peers behind peers.hpp, which includes neither library.
add_library(celldda_peers STATIC src/peers.cpp src/openvdb_peer.cpp src/nanovdb_peer.cpp)
target_include_directories(celldda_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(celldda_peers PUBLIC celldda::celldda PRIVATE celldda_peer_drivers celldda_project_options)
target_compile_definitions(celldda_peers INTERFACE CELLDDA_HAVE_PEERS=1)
# NanoVDB's DDA and HDDA leave mDelta unset on an axis with a zero direction, an axis they never
# step; GCC sees the read through the inlining and warns about NanoVDB's code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/nanovdb_peer.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
