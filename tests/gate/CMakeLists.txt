# celldda-gate with outside candidates, as a user runs it: celldda trace itself (must pass),
# the README's example (a naive DDA: must be caught, shrunk, written to JUnit and case files),
# and one deliberately broken candidate per way of misbehaving (each must be reported in its
# column, the gate must end on its own and exit 1). Each runs a few hundred rays.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_gate_run.py)
set(broken ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/misbehaving_candidate.py)
set(tool_fields "$<TARGET_FILE:celldda_tool> trace --convention {convention} --precision {precision} --level {level} --max-cells {max_cells}")
set(out ${CMAKE_CURRENT_BINARY_DIR})
# 200 rays, 2 threads, one batch a grid; the candidates' cap is small so that the Python
# ones stay quick on the long rays.
set(gate $<TARGET_FILE:celldda-gate> --rays 200 --tree-rays 0 --point-rays 0 --threads 2 --batch 100 --max-cells 2000 --quiet --modes exact)

add_test(NAME gate.candidate.celldda_trace_passes
  COMMAND ${check} ${out}/tool tool exit=0 identical=rays output~PASS:\ tool
    -- ${gate} --candidate "tool=${tool_fields}" --require exact,tool)

add_test(NAME gate.candidate.naive_example_caught
  COMMAND ${check} ${out}/naive naive exit=1 rays>0 identical<rays output~shrunk: junit=${out}/naive/junit.xml
    -- ${gate} --candidate "naive=${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/naive_dda.py --convention {convention} --precision {precision} --level {level} --max-cells {max_cells}"
       --require naive --shrink 1 --shrink-evaluations 12 --junit ${out}/naive/junit.xml --save-failures ${out}/naive/cases)
add_test(NAME gate.candidate.saved_failures_replay
  COMMAND ${check} ${out}/naive-replay exact exit=0 cases=${out}/naive/cases
    -- $<TARGET_FILE:celldda-gate> --rays 0 --tree-rays 0 --point-rays 0 --cases ${out}/naive/cases --modes exact --quiet)
set_tests_properties(gate.candidate.naive_example_caught PROPERTIES FIXTURES_SETUP naive_cases)
set_tests_properties(gate.candidate.saved_failures_replay PROPERTIES FIXTURES_REQUIRED naive_cases)

# One broken candidate per way of misbehaving (misbehaving_candidate.py picks the same rays in
# every process). Every ray it does not misbehave on must still be identical: the stream was
# resynchronised, or the candidate restarted after the last answered ray.
# The timeout: 60 s for a batch that a loaded 2-core machine answers in a few seconds; the
# hanging candidate gets 5 s and 3 restarts (a hang costs the timeout and two restarts, the
# ray alone and then the rest), enough to show a restart after a hang and the giving up while
# its test stays well inside its own TIMEOUT. The others keep the default 20 restarts.
function(broken_candidate behaviour timeout restarts)
  add_test(NAME gate.candidate.broken.${behaviour}
    COMMAND ${check} ${out}/${behaviour} broken exit=1 ${ARGN}
      -- ${gate} --candidate-timeout ${timeout} --candidate-restarts ${restarts} --require broken
         --candidate "broken=${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/misbehaving_candidate.py ${behaviour} ${tool_fields}")
  # The gate ends on its own: a test that outlives this has hung.
  set_tests_properties(gate.candidate.broken.${behaviour} PROPERTIES TIMEOUT 240)
endfunction()
broken_candidate(crash 60 20 crashes>0 unanswered>0 identical+unanswered=rays "output~signal 11 (SIGSEGV)")
broken_candidate(hang 5 3 hangs>0 unanswered>0 identical+unanswered=rays "output~no answer within 5 s"
  "output~candidate given up after its restarts")
broken_candidate(garbage 60 20 unparsable>0 identical+unparsable=rays crashes=0)
broken_candidate(renumber 60 20 unparsable>0 extra>0 crashes=0)
broken_candidate(duplicate 60 20 extra>0 identical=rays)
broken_candidate(too-few 60 20 unanswered>0 identical+unanswered=rays crashes=0)

# The gate's tree stage, short: every scene, query, convention, precision and space on a few
# rays; it passes only when rays were compared and none differs. Then one test per query that
# proves the stage can fail: with that query's answers nudged by one ulp (--tree-corrupt), the
# stage must count differences in that query's rows, print the ray, and exit 1. Built when the
# stage is (OpenVDB and NanoVDB found).
if(TARGET celldda_scenes AND TARGET celldda_oracle_trees)
  set(tree_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tree_stage.py)
  set(tree_gate $<TARGET_FILE:celldda-gate> --rays 0 --point-rays 0 --threads 2 --quiet)
  add_test(NAME gate.tree.scenes_agree
    COMMAND ${tree_check} ${out}/tree exit=0 status=passed rays>0 differences=0 world:nonempty>0
      float:nonempty>0 node:nonempty>0 active-whole:nonempty>0 zero-crossing:nonempty>0 nodes:nonempty>0
      -- ${tree_gate} --tree-rays 24)
  foreach(query active active-whole first spans nodes zero-crossing)
    # The fog has active tiles at every level; the zero crossing needs the level set's signs.
    set(kind fog)
    if(query STREQUAL "zero-crossing")
      set(kind level-set-sphere)
    endif()
    add_test(NAME gate.tree.corrupt_${query}_caught
      COMMAND ${tree_check} ${out}/tree-corrupt-${query} exit=1 status=failed ${query}:differences>0
        "output~FAIL tree ${kind}/" "output~  ray: " -- ${tree_gate} --tree-rays 12 --tree-kinds ${kind}
        --tree-corrupt ${query})
  endforeach()

  # The points stage, short: the point-clusters scene's five sets (three on its PointIndexGrid,
  # two on its PointDataGrid), a few rays each.
  add_test(NAME gate.points.scene_agrees
    COMMAND $<TARGET_FILE:celldda-gate> --rays 0 --tree-rays 0 --point-rays 40 --threads 2 --quiet
      --out ${out}/points)
  set_tests_properties(gate.points.scene_agrees PROPERTIES
    PASS_REGULAR_EXPRESSION "points stage: PASS" FAIL_REGULAR_EXPRESSION "FAIL|SKIPPED|differences: [1-9]")
endif()
