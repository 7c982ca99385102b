# The allocation check (allocation_test.cpp beside this file), a ctest test. Included by
# bench/CMakeLists.txt and, to run it with the default tests, by tests/CMakeLists.txt:
#   include(${PROJECT_SOURCE_DIR}/bench/allocation_test.cmake)
# Whichever includes it first defines it. It needs only the library, not Google Benchmark.
if(NOT TARGET celldda_allocation_test)
  add_executable(celldda_allocation_test ${CMAKE_CURRENT_LIST_DIR}/allocation_test.cpp)
  target_link_libraries(celldda_allocation_test PRIVATE celldda::celldda celldda_project_options)
  add_test(NAME allocation.zero_per_step COMMAND celldda_allocation_test)
endif()
