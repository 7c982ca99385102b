# The points' exact ray/sphere decisions (lib/include/celldda/points/sphere_hit.hpp): hand
# cases under the invariances, the domain's rejections and the filter's share, checked
# against the CORE reference of oracle/points.
if(NOT TARGET celldda_oracle_points)
  return()
endif()
add_executable(celldda_points_tests
  sphere_domain_test.cpp
  sphere_filter_share_test.cpp
  sphere_hit_cases_test.cpp
  sphere_search_paths_test.cpp
  grown_cells_test.cpp
  ball_lists_test.cpp
  box_reject_test.cpp
  grid_point_center_test.cpp
  look_ahead_test.cpp)
target_link_libraries(celldda_points_tests PRIVATE
  celldda::celldda celldda_oracle_points celldda_project_options GTest::gtest_main)
gtest_discover_tests(celldda_points_tests TEST_PREFIX "points." DISCOVERY_MODE PRE_TEST)
