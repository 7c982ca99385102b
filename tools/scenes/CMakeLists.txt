# celldda_scenes: the deterministic test scenes (include/celldda_scenes/), one function per
# kind, and their file writers; what `celldda scene` writes, and what the gate and the
# benchmarks can build in memory. Carries OpenVDB and NanoVDB; built when both adapters are.
if(NOT TARGET celldda_openvdb OR NOT TARGET celldda_nanovdb)
  message(STATUS "celldda: OpenVDB or NanoVDB not found: no scenes, no 'celldda scene' or 'trace --grid'")
  return()
endif()
add_library(celldda_scenes STATIC scenes.cpp scene_files.cpp)
target_include_directories(celldda_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(celldda_scenes PUBLIC celldda::openvdb celldda::nanovdb PRIVATE celldda_project_options)
