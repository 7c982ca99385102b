# Benchmarks (issue 5): celldda's modes beside OpenVDB's math::DDA and NanoVDB's DDA and HDDA
# (celldda-bench), their errors against the exact oracle (celldda-bench-errors), and the
# allocation check (a ctest test). Issue 8: the tree queries on the generated scenes beside
# OpenVDB's and NanoVDB's (celldda-bench too), their answers against the brute force
# (celldda-bench-tree-errors), and their allocation check. scripts/bench builds and runs them
# and writes the report.
find_package(benchmark REQUIRED)
# OpenVDB and NanoVDB come through the peers' drivers (peers/CMakeLists.txt).
if(NOT TARGET celldda_peer_drivers)
  message(FATAL_ERROR "the benchmarks need OpenVDB and NanoVDB (libopenvdb-dev, libnanovdb-dev)")
endif()

# Every traversal, one translation unit each: OpenVDB's and NanoVDB's headers stay apart.
add_library(celldda_bench_implementations STATIC
  celldda_modes.cpp
  baselines_openvdb.cpp
  baselines_nanovdb.cpp)
target_include_directories(celldda_bench_implementations PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(celldda_bench_implementations
  PUBLIC celldda::celldda benchmark::benchmark
  PRIVATE celldda_project_options celldda_peer_drivers)
# NanoVDB's DDA and HDDA leave mDelta unset on an axis with a zero direction, an axis they never
# step; GCC sees the read through the inlining and warns about NanoVDB's code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(baselines_nanovdb.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

# The tree benchmarks (issue 8): the generated scenes (tools/scenes' celldda_scenes, built
# with the tools) and every tree traversal, one translation unit per library as above.
if(NOT TARGET celldda_scenes)
  message(FATAL_ERROR "the tree benchmarks need the scenes: CELLDDA_BUILD_TOOLS=ON, with OpenVDB and NanoVDB")
endif()
add_library(celldda_bench_trees STATIC
  tree_scenes.cpp
  tree_celldda_openvdb.cpp
  tree_celldda_nanovdb.cpp
  tree_baselines_openvdb.cpp
  tree_baselines_nanovdb.cpp
  tree_benchmarks.cpp)
target_include_directories(celldda_bench_trees PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(celldda_bench_trees
  PUBLIC celldda::openvdb celldda::nanovdb benchmark::benchmark
  PRIVATE celldda_scenes celldda_project_options)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(tree_baselines_nanovdb.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

# The points benchmarks (issue 9): celldda's point hits beside the seed's recipe from OpenVDB
# parts and Embree's sphere points (Debian's libembree-dev), when Embree is found.
find_package(embree 3 QUIET)
if(embree_FOUND)
  add_executable(celldda-bench-points points_benchmarks.cpp points_embree.cpp)
  target_link_libraries(celldda-bench-points PRIVATE celldda::openvdb embree benchmark::benchmark celldda_project_options)
else()
  message(STATUS "celldda: Embree not found (libembree-dev): no celldda-bench-points")
endif()

# Instructions and branch mispredictions per step under callgrind (where the machine has no
# hardware counters), from valgrind's client-request header.
find_path(CELLDDA_CALLGRIND_INCLUDE valgrind/callgrind.h)
if(CELLDDA_CALLGRIND_INCLUDE)
  add_executable(celldda-bench-instructions instruction_counts.cpp)
  target_include_directories(celldda-bench-instructions PRIVATE ${CELLDDA_CALLGRIND_INCLUDE})
  target_link_libraries(celldda-bench-instructions PRIVATE celldda_bench_implementations celldda_project_options)
else()
  message(STATUS "celldda: valgrind/callgrind.h not found (valgrind): no celldda-bench-instructions")
endif()

add_executable(celldda-bench benchmarks.cpp)
target_link_libraries(celldda-bench PRIVATE celldda_bench_implementations celldda_bench_trees celldda_project_options)

if(NOT TARGET celldda_oracle)
  message(FATAL_ERROR "the benchmarks' error report needs the oracle: CELLDDA_BUILD_ORACLE=ON")
endif()
add_executable(celldda-bench-errors error_report.cpp)
target_link_libraries(celldda-bench-errors
  PRIVATE celldda_bench_implementations celldda_oracle celldda_project_options)
if(NOT TARGET celldda_oracle_trees)
  message(FATAL_ERROR "the tree benchmarks' error report needs the oracle's tree reference (OpenVDB)")
endif()
add_executable(celldda-bench-tree-errors tree_error_report.cpp)
target_link_libraries(celldda-bench-tree-errors
  PRIVATE celldda_bench_trees celldda_oracle_trees celldda_project_options)

# ctest looks for tests from the build folder's root, which only enable_testing() at the top
# level provides; with tests off, run `ctest --test-dir <build>/bench`.
enable_testing()
include(allocation_test.cmake)

# Zero heap allocations per ray in the tree benchmarks' celldda queries (tree_allocation_test.cpp).
add_executable(celldda_tree_benchmarks_allocation_test tree_allocation_test.cpp)
target_link_libraries(celldda_tree_benchmarks_allocation_test PRIVATE celldda_bench_trees celldda_project_options)
add_test(NAME allocation.tree_benchmarks_zero_per_ray COMMAND celldda_tree_benchmarks_allocation_test)
