# The tree queries through the OpenVDB adapter against the oracle's tree reference: built when
# the adapter is (OpenVDB found) and the oracle is. OpenVDB's headers stay in this executable.
if(NOT TARGET celldda_openvdb OR NOT TARGET celldda_oracle_trees)
  return()
endif()
add_executable(celldda_openvdb_tests tree_queries_openvdb_test.cpp)
target_link_libraries(celldda_openvdb_tests PRIVATE
  celldda::openvdb celldda_oracle_trees celldda_project_options GTest::gtest_main)
target_include_directories(celldda_openvdb_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(celldda_openvdb_tests TEST_PREFIX "openvdb." DISCOVERY_MODE PRE_TEST)

# The zero crossing on level-set spheres against the oracle's tree reference.
add_executable(celldda_openvdb_zero_crossing_tests zero_crossing_openvdb_test.cpp)
target_link_libraries(celldda_openvdb_zero_crossing_tests PRIVATE
  celldda::openvdb celldda_oracle_trees celldda_project_options GTest::gtest_main)
target_include_directories(celldda_openvdb_zero_crossing_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(celldda_openvdb_zero_crossing_tests TEST_PREFIX "openvdb." DISCOVERY_MODE PRE_TEST)

# OpenVDB's own tests reproduced (TestVolumeRayIntersector, TestLevelSetRayIntersector).
foreach(upstream volume_ray_intersector level_set_ray_intersector)
  add_executable(celldda_openvdb_${upstream}_upstream_tests ${upstream}_upstream_test.cpp)
  target_link_libraries(celldda_openvdb_${upstream}_upstream_tests PRIVATE
    celldda::openvdb celldda_oracle_trees celldda_project_options GTest::gtest_main)
  target_include_directories(celldda_openvdb_${upstream}_upstream_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(celldda_openvdb_${upstream}_upstream_tests TEST_PREFIX "openvdb." DISCOVERY_MODE PRE_TEST)
endforeach()

# World space through both adapters (contract section 10): needs NanoVDB's adapter too.
if(TARGET celldda_nanovdb)
  add_executable(celldda_world_adapter_tests world_openvdb_test.cpp)
  target_link_libraries(celldda_world_adapter_tests PRIVATE
    celldda::openvdb celldda::nanovdb celldda_oracle_trees celldda_project_options GTest::gtest_main)
  target_include_directories(celldda_world_adapter_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(celldda_world_adapter_tests TEST_PREFIX "openvdb." DISCOVERY_MODE PRE_TEST)
endif()

# Ray hits on a PointIndexGrid's and a PointDataGrid's points (contract section 13) against the brute force of
# oracle/points.
if(TARGET celldda_oracle_points)
  add_executable(celldda_openvdb_point_hits_tests
    point_index_hits_test.cpp point_index_cases_test.cpp point_data_hits_test.cpp)
  target_link_libraries(celldda_openvdb_point_hits_tests PRIVATE
    celldda::openvdb celldda_oracle_points celldda_project_options GTest::gtest_main)
  target_include_directories(celldda_openvdb_point_hits_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(celldda_openvdb_point_hits_tests TEST_PREFIX "openvdb." DISCOVERY_MODE PRE_TEST)
endif()
