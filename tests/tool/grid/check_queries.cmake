# Traces one scene grid's rays with `celldda trace --grid` in both conventions, both
# precisions, from its .vdb and its .nvdb file (or the FORMATS given), and checks every answer with the checker
# (grid_trace_check.cpp: the oracle's brute force on the .vdb grid):
#   cmake -DTOOL=... -DCHECK=... -DDIR=<fixtures> -DSCENE=<name> -DGRID=<grid> -DQUERY=<query>
#         -DSPACE=index|world [-DFORMATS=vdb] -P check_queries.cmake
cmake_minimum_required(VERSION 3.20)
set(flags_active --active)
set(flags_active-whole --active --tiles whole)
set(flags_first --first)
set(flags_spans --spans)
set(flags_nodes --nodes)
set(flags_zero-crossing --zero-crossing)
if(NOT FORMATS)
  set(FORMATS vdb nvdb)
endif()
set(space_flag)
if(SPACE STREQUAL "world")
  set(space_flag --world)
endif()
set(rays ${DIR}/${SCENE}-${GRID}-${SPACE}-rays.txt)
foreach(format IN LISTS FORMATS)
  foreach(convention cell node)
    foreach(precision double float)
      set(out ${DIR}/${SCENE}-${GRID}-${SPACE}-${QUERY}-${convention}-${precision}-${format}.txt)
      execute_process(COMMAND ${TOOL} trace --grid ${DIR}/${SCENE}.${format} --grid-name ${GRID} ${space_flag}
                              ${flags_${QUERY}} --convention ${convention} --precision ${precision} ${rays}
        RESULT_VARIABLE rc OUTPUT_FILE ${out} ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "trace --grid ${SCENE}.${format} ${QUERY} ${convention} ${precision}: exit status ${rc}\n${err}")
      endif()
      execute_process(COMMAND ${CHECK} check ${DIR}/${SCENE}.vdb ${GRID} ${QUERY} ${convention} ${precision} ${SPACE}
                              ${rays} ${out}
        RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${SCENE}.${format} ${QUERY} ${convention} ${precision}: ${report}${err}")
      endif()
      message(STATUS "${SCENE}.${format} ${convention} ${precision}: ${report}")
    endforeach()
  endforeach()
endforeach()
