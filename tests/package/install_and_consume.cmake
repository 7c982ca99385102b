# SOURCE: celldda's tree; WORK: a scratch folder; CONSUMER: the outside project.
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/celldda -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_INSTALL_PREFIX=${WORK}/prefix -DCELLDDA_BUILD_TOOLS=OFF -DCELLDDA_BUILD_TESTS=OFF
    -DCELLDDA_BUILD_ORACLE=OFF -DCELLDDA_BUILD_PROPS=OFF)
run(${CMAKE_COMMAND} --build ${WORK}/celldda --target install)
run(${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/consumer -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${WORK}/prefix)
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
run(${WORK}/consumer/consumer)
# CONSUMER_OPENVDB (optional): the outside project that uses the `openvdb` component.
if(CONSUMER_OPENVDB)
  run(${CMAKE_COMMAND} -S ${CONSUMER_OPENVDB} -B ${WORK}/consumer_openvdb -G ${GENERATOR}
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix)
  run(${CMAKE_COMMAND} --build ${WORK}/consumer_openvdb)
  run(${WORK}/consumer_openvdb/consumer_openvdb)
endif()
# CONSUMER_NANOVDB (optional): the outside project that uses the `nanovdb` component.
if(CONSUMER_NANOVDB)
  run(${CMAKE_COMMAND} -S ${CONSUMER_NANOVDB} -B ${WORK}/consumer_nanovdb -G ${GENERATOR}
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix)
  run(${CMAKE_COMMAND} --build ${WORK}/consumer_nanovdb)
  run(${WORK}/consumer_nanovdb/consumer_nanovdb)
endif()
