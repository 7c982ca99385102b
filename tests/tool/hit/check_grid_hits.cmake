# Hits one scene's PointDataGrid with `celldda hit --grid` and checks every answer with the
# checker (hit_grid_check.cpp: the CORE brute force over every ball, read through OpenVDB):
#   cmake -DTOOL=... -DCHECK=... -DGRIDFILE=<.vdb> -DGRID=<name> -DRAYS=<world rays> -DRADIUS=<r>
#         -DQUERY=first|all -DOUT=<output file> -P check_grid_hits.cmake
cmake_minimum_required(VERSION 3.20)
set(flags_first)
set(flags_all --all)
execute_process(COMMAND ${TOOL} hit --grid ${GRIDFILE} --grid-name ${GRID} --radius ${RADIUS} ${flags_${QUERY}} ${RAYS}
  RESULT_VARIABLE rc OUTPUT_FILE ${OUT} ERROR_VARIABLE err)
# Exit status 1: some ray was refused (the rays include semi-infinite ones); the checker says
# whether exactly those were.
if(NOT rc EQUAL 0 AND NOT rc EQUAL 1)
  message(FATAL_ERROR "hit --grid ${GRIDFILE} ${QUERY}: exit status ${rc}\n${err}")
endif()
execute_process(COMMAND ${CHECK} ${GRIDFILE} ${GRID} ${RADIUS} ${QUERY} ${RAYS} ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GRIDFILE} ${QUERY}: ${report}${err}")
endif()
message(STATUS "${GRIDFILE} ${QUERY} radius ${RADIUS}: ${report}")
