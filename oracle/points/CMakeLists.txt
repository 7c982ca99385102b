# The reference for the points' ray/sphere decisions (lib/include/celldda/points/sphere_hit.hpp):
# CGAL's CORE exact algebraic numbers, on its own route, never calling the library's code.
find_package(CGAL REQUIRED COMPONENTS Core)
add_library(celldda_oracle_points STATIC src/sphere_reference.cpp)
target_include_directories(celldda_oracle_points PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(celldda_oracle_points
  PUBLIC celldda
  PRIVATE CGAL::CGAL_Core celldda_project_options)
