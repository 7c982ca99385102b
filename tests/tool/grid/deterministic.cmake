# `celldda scene` twice with one seed gives the same bytes (.vdb and .nvdb), and with another
# seed other bytes:
#   cmake -DTOOL=... -DDIR=<scratch> -DKIND=<kind> -DSIZE=<size> -P deterministic.cmake
cmake_minimum_required(VERSION 3.20)
file(MAKE_DIRECTORY ${DIR})
foreach(format vdb nvdb)
  set(flag)
  if(format STREQUAL "nvdb")
    set(flag --nanovdb)
  endif()
  foreach(run first again other)
    set(seed 424242)
    if(run STREQUAL "other")
      set(seed 424243)
    endif()
    execute_process(COMMAND ${TOOL} scene --kind ${KIND} --size ${SIZE} --seed ${seed} ${flag}
                            --output ${DIR}/${KIND}-${run}.${format}
      RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT out MATCHES "seed ${seed} ")
      message(FATAL_ERROR "scene --kind ${KIND} --seed ${seed}: exit status ${rc}, printed '${out}'\n${err}")
    endif()
    file(SHA256 ${DIR}/${KIND}-${run}.${format} hash_${run})
  endforeach()
  if(NOT hash_first STREQUAL hash_again)
    message(FATAL_ERROR "${KIND}.${format}: one seed, two different files")
  endif()
  # The level set has no random choice: its .nvdb is the same for any seed (the .vdb differs in
  # the UUID drawn from the seed).
  if(KIND STREQUAL "level-set-sphere" AND format STREQUAL "nvdb")
    if(NOT hash_first STREQUAL hash_other)
      message(FATAL_ERROR "${KIND}.${format}: the seed changed a scene that draws nothing")
    endif()
  elseif(hash_first STREQUAL hash_other)
    message(FATAL_ERROR "${KIND}.${format}: two seeds, the same file")
  endif()
  message(STATUS "${KIND}.${format}: ${hash_first}")
endforeach()
