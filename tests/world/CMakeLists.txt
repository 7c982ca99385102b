# World space (contract section 10): the flat world traversal against the oracle's own world
# traversal, and the tree queries for world rays against it filtered. Needs the oracle.
if(NOT TARGET celldda_oracle)
  return()
endif()
add_executable(celldda_world_tests world_traversal_test.cpp world_tree_test.cpp
  world_rounding_ties_test.cpp world_search_test.cpp world_numerator_cancellation_test.cpp)
target_link_libraries(celldda_world_tests PRIVATE
  celldda::celldda celldda_oracle celldda_project_options GTest::gtest_main)
target_include_directories(celldda_world_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(celldda_world_tests TEST_PREFIX "world." DISCOVERY_MODE PRE_TEST)
