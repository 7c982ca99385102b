find_package(GTest REQUIRED)
include(GoogleTest)

# The library's unit tests: each file tests one idea and is an executable of its own,
# celldda_test_<file>, so that a change to one header rebuilds only the files that include it
# and one test can be built and run alone (scripts/mutants builds a mutant's known killer first).
set(celldda_unit_test_files
  bounded_double_test.cpp
  contract_examples_test.cpp
  end_location_test.cpp
  enum_names_test.cpp
  error_free_test.cpp
  exact_accumulator_test.cpp
  exact_signs_test.cpp
  expansion_test.cpp
  fast_mode_float_order_test.cpp
  fast_mode_subnormal_direction_test.cpp
  fast_worst_cases_test.cpp
  filtered_value_test.cpp
  hand_worked_test.cpp
  instant_test.cpp
  instant_voxel_filter_test.cpp
  invariance_test.cpp
  product_exactness_test.cpp
  rejection_test.cpp
  rounded_quotient_test.cpp
  rounding_fallback_test.cpp
  tie_compare_guard_test.cpp
  time_scaling_extremes_test.cpp
  tree_early_stop_test.cpp
  tree_traversal_test.cpp
  zero_crossing_refine_test.cpp
  zero_crossing_test.cpp
)
foreach(file IN LISTS celldda_unit_test_files)
  string(REGEX REPLACE "_test\\.cpp$" "" name "${file}")
  add_executable(celldda_test_${name} ${file})
  target_link_libraries(celldda_test_${name} PRIVATE celldda::celldda celldda_project_options
                                                     GTest::gtest_main)
  target_include_directories(celldda_test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(celldda_test_${name} PRIVATE
    CELLDDA_CONTRACT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/contract"
    CELLDDA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(celldda_test_${name})
endforeach()
if(CELLDDA_BUILD_TOOLS)
  add_subdirectory(tool)
endif()
add_subdirectory(package)
add_subdirectory(peers)
add_subdirectory(openvdb)
add_subdirectory(nanovdb)
add_subdirectory(world)
add_subdirectory(points)
if(CELLDDA_BUILD_ORACLE AND CELLDDA_BUILD_TOOLS)
  add_subdirectory(gate)
endif()

# Zero heap allocations per ray in the tree queries (tree_allocation_test.cpp, a plain main).
add_executable(celldda_tree_allocation_test tree_allocation_test.cpp)
target_link_libraries(celldda_tree_allocation_test PRIVATE celldda::celldda celldda_project_options)
target_include_directories(celldda_tree_allocation_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME allocation.tree_queries_zero_per_ray COMMAND celldda_tree_allocation_test)

# Zero heap allocations per step, in every mode (bench/allocation_test.cpp).
include(${PROJECT_SOURCE_DIR}/bench/allocation_test.cmake)

# Every mutant of tests/mutants/ still applies to lib/ as it is now: scripts/mutants reports one
# that does not as an error, so a change to lib/ must carry its mutants along.
find_program(CELLDDA_GIT git)
if(CELLDDA_GIT)
  add_test(NAME mutants.every_patch_applies
           COMMAND sh -c "status=0; for p in tests/mutants/*.patch; do \"$0\" apply --check \"$p\" || { echo \"does not apply: $p\"; status=1; }; done; exit $status"
                   ${CELLDDA_GIT}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  message(STATUS "git not found: the test that every mutant applies is not built")
endif()
