# The oracle's self-checks: GoogleTest for the library, cmake/check_tool_run.cmake for the command.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(celldda_oracle_tests
  cases_test.cpp
  contract_examples_test.cpp
  random_rays.cpp
  random_rays_test.cpp
  ray_file.cpp
  rejection_test.cpp
  rounding_test.cpp
  trace_output.cpp
  traversal_check.cpp
  traversal_test.cpp)
target_link_libraries(celldda_oracle_tests PRIVATE
  celldda_oracle GTest::gtest_main celldda_project_options)
target_compile_definitions(celldda_oracle_tests PRIVATE
  CELLDDA_CONTRACT_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/contract"
  CELLDDA_ORACLE_CASES_DIR="${PROJECT_SOURCE_DIR}/oracle/cases")
gtest_discover_tests(celldda_oracle_tests TEST_PREFIX "oracle." DISCOVERY_MODE PRE_TEST)

# oracle_tool_test(<name> <allowed exit statuses, '|'-separated> [INPUT <stdin file>]
#                  [EXPECTED <file>] ARGS <arguments...>)
function(oracle_tool_test name allowed_rc)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "INPUT;EXPECTED" "ARGS")
  list(JOIN arg_ARGS "|" args)
  set(definitions "-DTOOL=$<TARGET_FILE:celldda-oracle>" "-DARGS=${args}"
    "-DALLOWED_RC=${allowed_rc}")
  if(arg_INPUT)
    list(APPEND definitions "-DINPUT=${arg_INPUT}")
  endif()
  if(arg_EXPECTED)
    list(APPEND definitions "-DEXPECTED=${arg_EXPECTED}")
  endif()
  add_test(NAME oracle.tool.${name}
    COMMAND ${CMAKE_COMMAND} ${definitions} -P ${PROJECT_SOURCE_DIR}/cmake/check_tool_run.cmake)
endfunction()

set(contract ${PROJECT_SOURCE_DIR}/tests/data/contract)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)

foreach(convention cell node)
  foreach(precision double float)
    oracle_tool_test(contract_${convention}_${precision} 0
      EXPECTED ${contract}/expected-${convention}-${precision}.txt
      ARGS trace --convention ${convention} --precision ${precision} ${contract}/rays.txt)
  endforeach()
endforeach()
oracle_tool_test(standard_input 0 INPUT ${contract}/rays.txt
  EXPECTED ${contract}/expected-cell-double.txt ARGS trace)
oracle_tool_test(dash_is_standard_input 0 INPUT ${contract}/rays.txt
  EXPECTED ${contract}/expected-node-float.txt ARGS trace - --convention=node --precision=float)
oracle_tool_test(exact 0 EXPECTED ${data}/expected-exact-node.txt
  ARGS trace --convention node --exact ${data}/exact-rays.txt)
oracle_tool_test(rejected 1 EXPECTED ${data}/expected-rejected.txt ARGS trace ${data}/rejected.txt)
oracle_tool_test(truncated 1 EXPECTED ${data}/expected-truncated.txt
  ARGS trace --max-cells=2 ${data}/truncated.txt)

# The hard cases: all traced whole in double; in float some are rejected (see cases_test.cpp).
file(GLOB case_files ${PROJECT_SOURCE_DIR}/oracle/cases/*.txt)
foreach(convention cell node)
  foreach(level 0 3)
    oracle_tool_test(cases_${convention}_double_level${level} 0
      ARGS trace --convention ${convention} --level ${level} ${case_files})
    oracle_tool_test(cases_${convention}_float_level${level} "0|1"
      ARGS trace --convention ${convention} --precision float --level ${level} ${case_files})
  endforeach()
endforeach()

oracle_tool_test(help 0 ARGS --help)
oracle_tool_test(trace_help 0 ARGS trace --help)
oracle_tool_test(no_command 2)
oracle_tool_test(unknown_command 2 ARGS bogus)
oracle_tool_test(level_too_high 2 ARGS trace --level 32)
oracle_tool_test(level_negative 2 ARGS trace --level -1)
oracle_tool_test(level_not_a_number 2 ARGS trace --level 1x)
oracle_tool_test(unknown_convention 2 ARGS trace --convention voxel)
oracle_tool_test(unknown_precision 2 ARGS trace --precision half)
oracle_tool_test(negative_cap 2 ARGS trace --max-cells -5)
oracle_tool_test(zero_cap 2 ARGS trace --max-cells 0)
oracle_tool_test(missing_value 2 ARGS trace --max-cells)
oracle_tool_test(unknown_option 2 ARGS trace --fast)
oracle_tool_test(missing_file 2 ARGS trace ${data}/no-such-file.txt)
