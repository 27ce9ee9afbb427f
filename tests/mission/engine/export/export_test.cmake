# Installs manobra's mission component into a fresh prefix, builds the outside project against it,
# and runs it.  -DBUILD_DIR=… -DSOURCE_DIR=… -DWORK_DIR=… -DCXX=… [-DSANITIZE=…]
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component mission)
if(NOT EXISTS ${prefix}/include/manobra/mission/engine.h)
  message(FATAL_ERROR "headers not installed")
endif()
# The outside project uses the same compiler; a sanitized manobra needs its runtime linked in too.
set(extra)
if(SANITIZE)
  list(APPEND extra "-DCMAKE_CXX_FLAGS=-fsanitize=${SANITIZE}")
endif()
run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/mission/engine/export -B ${WORK_DIR}/build
         -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX}
         -DMANOBRA_EXAMPLES=${SOURCE_DIR}/examples ${extra})
run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
run_step(${WORK_DIR}/build/consumer)
message(STATUS "outside project built and ran against ${prefix}")
