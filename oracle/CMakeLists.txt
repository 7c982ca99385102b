# The exact oracle: the traversal of docs/contract.md in CGAL's exact rationals (GMP's
# mpq_class), the `celldda-oracle` command, and the oracle's own self-checks.
find_package(CGAL REQUIRED)
# CGAL picks GMP's C++ classes as CGAL::Exact_rational only when it found gmpxx; the oracle's
# inner loop works on mpq_class directly.
if(NOT GMPXX_FOUND OR NOT CGAL_WITH_GMPXX)
  message(FATAL_ERROR "the celldda oracle needs CGAL configured with GMP's gmpxx (libgmp-dev)")
endif()

add_library(celldda_oracle STATIC
  src/axis_crossings.cpp
  src/axis_lattice.cpp
  src/membership.cpp
  src/rounding.cpp
  src/trace.cpp
  src/validation.cpp)
add_library(celldda::oracle ALIAS celldda_oracle)
target_include_directories(celldda_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(celldda_oracle
  PUBLIC celldda CGAL::CGAL
  PRIVATE celldda_project_options)

add_executable(celldda-oracle
  tool/main.cpp
  tool/trace_command.cpp
  tool/trace_options.cpp)
target_link_libraries(celldda-oracle PRIVATE celldda_oracle celldda_project_options)

add_subdirectory(trees)
add_subdirectory(points)
add_subdirectory(gate)
if(CELLDDA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
