# The install.consumer test: `cmake --install` the build into a prefix, move
# the prefix (the program must find its models wherever it lives), then build
# and run tests/consumer against the installed package.
#   cmake -DBUILD=<build dir> -DSOURCE=<tests/consumer> -DWORK=<scratch dir> -P check_install.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/first-prefix)
file(RENAME ${WORK}/first-prefix ${WORK}/prefix)

set(ENV{MRTA_MODELS} "")
run(${WORK}/prefix/bin/mrta models)
if(NOT output MATCHES "minmax-depot")
  message(FATAL_ERROR "the installed mrta does not find its shipped models:\n${output}")
endif()

run(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/consumer -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
run(${WORK}/consumer/train_own_agent ${WORK}/own-run)
if(NOT output MATCHES "own agent: step 5, validation cost [0-9.]+")
  message(FATAL_ERROR "unexpected output of the consumer:\n${output}")
endif()
if(NOT EXISTS ${WORK}/own-run/checkpoints/latest.json)
  message(FATAL_ERROR "the consumer's run wrote no checkpoint")
endif()
message(STATUS "${output}")
