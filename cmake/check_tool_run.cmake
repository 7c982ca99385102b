# Runs a command-line tool (celldda, celldda-oracle) once as a user would and checks its exit
# status, its standard output against EXPECTED without that file's '#' lines, and that
# stdout+stderr match the regular expression MATCH.
#   cmake -DTOOL=<exe> -DARGS=<a|b|c> -DALLOWED_RC=<0|1> [-DINPUT=<stdin file>]
#         [-DEXPECTED=<file>] [-DMATCH=<regex>] -P check_tool_run.cmake
# Lists use '|' so that they survive add_test.
cmake_minimum_required(VERSION 3.20)  # script mode starts with no policies set (IN_LIST)
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" allowed "${ALLOWED_RC}")
set(stdin)
if(DEFINED INPUT)
  set(stdin INPUT_FILE "${INPUT}")
endif()
execute_process(COMMAND "${TOOL}" ${args} ${stdin}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc IN_LIST allowed)
  message(FATAL_ERROR "exit status '${rc}', expected ${ALLOWED_RC}\nstderr:\n${err}")
endif()
if(rc EQUAL 2 AND err STREQUAL "")
  message(FATAL_ERROR "exit status 2 without a message on stderr")
endif()
if(DEFINED EXPECTED)
  file(STRINGS "${EXPECTED}" lines)
  set(expected "")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^#")
      string(APPEND expected "${line}\n")
    endif()
  endforeach()
  if(NOT out STREQUAL expected)
    message(FATAL_ERROR "output differs from ${EXPECTED}\n--- got:\n${out}--- expected:\n${expected}")
  endif()
endif()
if(DEFINED MATCH AND NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}':\n${out}${err}")
endif()
