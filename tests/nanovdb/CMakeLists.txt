# The same grids through the NanoVDB adapter and the OpenVDB adapter (the NanoVDB grid made
# with nanovdb::openToNanoVDB): every query identical, and the NanoVDB answers against the
# oracle's tree reference. Built when both adapters and the oracle are.
if(NOT TARGET celldda_nanovdb OR NOT TARGET celldda_openvdb OR NOT TARGET celldda_oracle_trees)
  return()
endif()
add_executable(celldda_nanovdb_tests same_answers_nanovdb_test.cpp)
target_link_libraries(celldda_nanovdb_tests PRIVATE
  celldda::nanovdb celldda::openvdb celldda_oracle_trees celldda_project_options GTest::gtest_main)
target_include_directories(celldda_nanovdb_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(celldda_nanovdb_tests TEST_PREFIX "nanovdb." DISCOVERY_MODE PRE_TEST)

# The zero crossing through NanoVDB, and firstActive's regressions (OpenVDB #1500, #2009).
foreach(test zero_crossing first_active_regressions)
  add_executable(celldda_nanovdb_${test}_tests ${test}_nanovdb_test.cpp)
  target_link_libraries(celldda_nanovdb_${test}_tests PRIVATE
    celldda::nanovdb celldda::openvdb celldda_oracle_trees celldda_project_options GTest::gtest_main)
  target_include_directories(celldda_nanovdb_${test}_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(celldda_nanovdb_${test}_tests TEST_PREFIX "nanovdb." DISCOVERY_MODE PRE_TEST)
endforeach()
