# The command-line tool, run as a user runs it.
set(run ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:celldda_tool>)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(contract ${PROJECT_SOURCE_DIR}/tests/data/contract)

foreach(convention cell node)
  foreach(precision double float)
    add_test(NAME tool.contract.${convention}.${precision}
      COMMAND ${run} "-DARGS=trace;--convention;${convention};--precision;${precision};${contract}/rays.txt"
        -DEXPECTED=${contract}/expected-${convention}-${precision}.txt -DEXIT=0 -P ${here}/run_tool.cmake)
  endforeach()
endforeach()
add_test(NAME tool.mixed_input_from_stdin
  COMMAND ${run} "-DARGS=trace;--convention=node" -DINPUT=${here}/mixed_input.txt
    -DEXPECTED=${here}/mixed_expected.txt -DEXIT=1 -P ${here}/run_tool.cmake)
add_test(NAME tool.truncated_at_cap
  COMMAND ${run} "-DARGS=trace;--max-cells;3;${here}/long_ray.txt"
    -DEXPECTED=${here}/long_expected.txt -DEXIT=1 -P ${here}/run_tool.cmake)
add_test(NAME tool.level_and_mode_options
  COMMAND ${run} "-DARGS=trace;--level;3;--mode;fast;--precision;float;${here}/long_ray.txt"
    "-DMATCH=^ray 0 125\n0 0 0 0x0p\\+0 0x1.ep\\+2\n" -DEXIT=0 -P ${here}/run_tool.cmake)
add_test(NAME tool.seed_mode
  COMMAND ${run} "-DARGS=trace;--mode;seed;${contract}/rays.txt" "-DMATCH=ray 11 " -DEXIT=0
    -P ${here}/run_tool.cmake)
add_test(NAME tool.help
  COMMAND ${run} "-DARGS=--help" "-DMATCH=trace" -DEXIT=0 -P ${here}/run_tool.cmake)
add_test(NAME tool.trace_help
  COMMAND ${run} "-DARGS=trace;--help" "-DMATCH=--convention.*--precision.*--mode.*--level.*--max-cells"
    -DEXIT=0 -P ${here}/run_tool.cmake)
foreach(bad "--convention;edge" "--precision;half" "--mode;magic" "--level;32" "--level;-1"
            "--max-cells;0" "--max-cells;ten" "--frobnicate" "--level" "no-such-file.txt")
  string(REPLACE ";" "_" name "${bad}")
  add_test(NAME tool.bad_arguments.${name}
    COMMAND ${run} "-DARGS=trace;${bad}" "-DMATCH=celldda trace: " -DEXIT=2 -P ${here}/run_tool.cmake)
endforeach()
add_test(NAME tool.unknown_command
  COMMAND ${run} "-DARGS=untrace" "-DMATCH=unknown command" -DEXIT=2 -P ${here}/run_tool.cmake)
