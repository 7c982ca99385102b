# celldda-gate: the library's modes against the oracle on a seeded corpus of hard rays.
add_executable(celldda-gate
  answer_stream.cpp
  candidate.cpp
  candidate_process.cpp
  case_files.cpp
  ci_outputs.cpp
  comparison.cpp
  failure_report.cpp
  gate_corpus.cpp
  gate_main.cpp
  shrink.cpp
  tally.cpp
  points_stage_summary.cpp
  tree_stage_summary.cpp)
target_link_libraries(celldda-gate PRIVATE celldda_oracle celldda_project_options)
# tests/ for the hard-ray constructions the corpus shares with the properties.
target_include_directories(celldda-gate PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# OpenVDB's and NanoVDB's traversals as built-in candidates, when found.
if(TARGET celldda_peers)
  target_link_libraries(celldda-gate PRIVATE celldda_peers)
endif()
# The tree and points stages (tree_stage*.cpp, points_stage.cpp, the only files with OpenVDB): the
# built-in scenes' tree and point queries against the oracle's brute forces, when the scenes, the
# adapters and the references are built.
if(TARGET celldda_scenes AND TARGET celldda_oracle_trees AND TARGET celldda_oracle_points)
  target_sources(celldda-gate PRIVATE tree_stage.cpp tree_stage_float.cpp tree_stage_points.cpp
    points_stage.cpp)
  target_link_libraries(celldda-gate PRIVATE celldda_scenes celldda_oracle_trees celldda_oracle_points)
  target_compile_definitions(celldda-gate PRIVATE CELLDDA_HAVE_TREE_STAGE)
else()
  message(STATUS "celldda: no OpenVDB or NanoVDB: celldda-gate's tree stage is not built (it says so when run)")
endif()
find_package(Threads REQUIRED)
target_link_libraries(celldda-gate PRIVATE Threads::Threads)
# The reproduction line a failure prints names the two tools by their built paths.
if(TARGET celldda_tool)
  set(tool_path "$<TARGET_FILE:celldda_tool>")
else()
  set(tool_path "celldda")
endif()
target_compile_definitions(celldda-gate PRIVATE CELLDDA_TOOL_PATH="${tool_path}"
  CELLDDA_ORACLE_TOOL_PATH="$<TARGET_FILE:celldda-oracle>")

if(CELLDDA_BUILD_TESTS)
  # The differential gate of every test run: 24,000 rays, exact mode, both cores (the tree
  # stage's short run is gate.tree.scenes_agree).
  add_test(NAME oracle.gate.differential
    COMMAND celldda-gate --rays 24000 --tree-rays 0 --modes exact --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/ctest)
  # Every kept hard case, in every grid and precision. Its points stage would repeat the one
  # above ray for ray (the same default seed): off.
  add_test(NAME oracle.gate.cases
    COMMAND celldda-gate --rays 0 --tree-rays 0 --point-rays 0 --cases ${PROJECT_SOURCE_DIR}/oracle/cases
      --modes exact --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/ctest-cases)
endif()
