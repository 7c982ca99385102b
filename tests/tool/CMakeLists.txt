# The command-line tool, run as a user runs it (cmake/check_tool_run.cmake).
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(contract ${PROJECT_SOURCE_DIR}/tests/data/contract)

# tool_test(<name> <exit status> ARGS <arguments...> [INPUT <stdin file>] [EXPECTED <file>]
#           [MATCH <regex>])
function(tool_test name exit_status)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "INPUT;EXPECTED;MATCH" "ARGS")
  list(JOIN arg_ARGS "|" args)
  set(definitions "-DTOOL=$<TARGET_FILE:celldda_tool>" "-DARGS=${args}" "-DALLOWED_RC=${exit_status}")
  foreach(option INPUT EXPECTED MATCH)
    if(DEFINED arg_${option})
      list(APPEND definitions "-D${option}=${arg_${option}}")
    endif()
  endforeach()
  add_test(NAME tool.${name}
    COMMAND ${CMAKE_COMMAND} ${definitions} -P ${PROJECT_SOURCE_DIR}/cmake/check_tool_run.cmake)
endfunction()

foreach(convention cell node)
  foreach(precision double float)
    tool_test(contract.${convention}.${precision} 0
      ARGS trace --convention ${convention} --precision ${precision} ${contract}/rays.txt
      EXPECTED ${contract}/expected-${convention}-${precision}.txt)
  endforeach()
endforeach()
tool_test(mixed_input_from_stdin 1 ARGS trace --convention=node
  INPUT ${here}/mixed_input.txt EXPECTED ${here}/mixed_expected.txt)
# Every mode and precision, cut by the cap and whole (the tool counts, then prints, each
# through trace()): on this ray all three modes list the same 1000 entries.
foreach(mode exact seed fast)
  foreach(precision double float)
    tool_test(truncated_at_cap.${mode}.${precision} 1
      ARGS trace --mode ${mode} --precision ${precision} --max-cells 3 ${here}/long_ray.txt
      EXPECTED ${here}/long_expected.txt)
    tool_test(whole_list.${mode}.${precision} 0
      ARGS trace --mode ${mode} --precision ${precision} ${here}/long_ray.txt
      MATCH "^ray 0 1000\n0 0 0 0x0p\\+0 0x1p-1\n.*\n999 0 0 0x1.f34p\\+9 0x1.f38p\\+9\n$")
  endforeach()
endforeach()
# Ray 0 starts at (0.5, 0.5, 0.5), the lower corner of cell (1, 1, 1), and reaches x = 1.5 at
# t = 1 = t1: cell 1 entered at t0 = -0, printed +0, then cell 2's zero-length entry at t1.
# Ray 1 is unreadable; exit status 1 for it.
tool_test(number_syntax 1 ARGS trace ${here}/number_syntax_input.txt
  MATCH "^ray 0 2\n1 1 1 0x0p\\+0 0x1p\\+0\n2 1 1 0x1p\\+0 0x1p\\+0\nerror 1 unreadable line\n$")
# The float origin is 1 + 2^-23 (float_decimal_input.txt says why): it leaves cell 1 at x = 1.5,
# at t = 1/2 - 2^-23 = 0x1.fffff8p-2, a float. Read through double, the origin would be 1 and
# that exit 1/2.
tool_test(float_reads_decimals_once 0 ARGS trace --precision float ${here}/float_decimal_input.txt
  MATCH "^ray 0 2\n1 1 1 0x0p\\+0 0x1.fffff8p-2\n2 1 1 0x1.fffff8p-2 0x1p\\+0\n$")
tool_test(level_and_mode_options 0 ARGS trace --level 3 --mode fast --precision float ${here}/long_ray.txt
  MATCH "^ray 0 125\n0 0 0 0x0p\\+0 0x1.ep\\+2\n")
tool_test(seed_mode 0 ARGS trace --mode seed ${contract}/rays.txt MATCH "ray 11 ")
tool_test(help 0 ARGS --help MATCH "trace")
tool_test(trace_help 0 ARGS trace --help MATCH "--convention.*--precision.*--mode.*--level.*--max-cells")
foreach(bad "--convention;edge" "--precision;half" "--mode;magic" "--level;32" "--level;-1"
            "--max-cells;0" "--max-cells;ten" "--frobnicate" "--level" "no-such-file.txt")
  string(REPLACE ";" "_" name "${bad}")
  tool_test(bad_arguments.${name} 2 ARGS trace ${bad} MATCH "celldda trace: ")
endforeach()
tool_test(unknown_command 2 ARGS untrace MATCH "unknown command")
