# RapidCheck property tests (issue #4): exact mode against the oracle and the contract's
# invariants, on generated rays aimed at the edges. RC_PARAMS tunes them (README.md).
find_package(rapidcheck CONFIG REQUIRED)
find_package(GTest REQUIRED)
include(GoogleTest)

if(NOT TARGET celldda_oracle)
  message(FATAL_ERROR "the property tests compare against the oracle: set CELLDDA_BUILD_ORACLE=ON")
endif()

add_executable(celldda_props
  main.cpp
  difference.cpp
  exact_checks.cpp
  generators.cpp
  oracle_list.cpp
  sphere_generators.cpp
  tree_generators.cpp
  approximate_modes_prop.cpp
  block_level_prop.cpp
  contiguity_prop.cpp
  exact_vs_oracle_prop.cpp
  monotone_steps_prop.cpp
  offset_identity_prop.cpp
  precision_agreement_prop.cpp
  product_range_ties_prop.cpp
  range_ends_prop.cpp
  point_hits_prop.cpp
  sphere_vs_reference_prop.cpp
  translation_prop.cpp
  tree_vs_oracle_prop.cpp
  zero_length_prop.cpp)
# tests/ for the shared test helpers (support/trace_list.hpp, support/set_tree.hpp, ...).
target_include_directories(celldda_props PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(celldda_props PRIVATE
  celldda_oracle celldda_oracle_points rapidcheck_gtest GTest::gtest celldda_project_options)
gtest_discover_tests(celldda_props TEST_PREFIX "props." DISCOVERY_MODE PRE_TEST)

# The fuzz targets' replay build (plain g++ programs) runs their corpora in every ctest run;
# when CELLDDA_BUILD_FUZZ is on, the top level adds fuzz/ itself.
if(NOT CELLDDA_BUILD_FUZZ)
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${CMAKE_BINARY_DIR}/fuzz-replay)
endif()
