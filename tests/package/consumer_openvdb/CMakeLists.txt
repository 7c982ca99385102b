# An outside project using the OpenVDB adapter through the installed package's component.
cmake_minimum_required(VERSION 3.20)
project(celldda_openvdb_consumer LANGUAGES CXX)
find_package(celldda 0.1 CONFIG REQUIRED COMPONENTS openvdb)
add_executable(consumer_openvdb main.cpp)
target_link_libraries(consumer_openvdb PRIVATE celldda::openvdb)
