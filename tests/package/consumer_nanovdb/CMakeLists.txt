# An outside project using the NanoVDB adapter through the installed package's component.
cmake_minimum_required(VERSION 3.20)
project(celldda_nanovdb_consumer LANGUAGES CXX)
find_package(celldda 0.1 CONFIG REQUIRED COMPONENTS nanovdb)
add_executable(consumer_nanovdb main.cpp)
target_link_libraries(consumer_nanovdb PRIVATE celldda::nanovdb)
