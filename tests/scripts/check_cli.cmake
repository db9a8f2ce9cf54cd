# Runs `${CESF} ${ARGS}` (ARGS a ;-list) and requires exit status ${RC} and, on stderr,
# the text ${EXPECT}.
execute_process(COMMAND ${CESF} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${RC})
  message(FATAL_ERROR "expected exit status ${RC}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${err}" "${EXPECT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "stderr does not contain '${EXPECT}':\n${err}")
endif()
