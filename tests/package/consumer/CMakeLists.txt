# An outside project: it knows celldda only through its installed package.
cmake_minimum_required(VERSION 3.20)
project(celldda_consumer LANGUAGES CXX)
find_package(celldda 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE celldda::celldda)
