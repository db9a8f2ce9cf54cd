# Runs cesf-exact on DECK into WORK and checks its outputs with check_exact.py.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${EXACT} ${DECK} --cells 200 --points 501 --out ${WORK} --waves
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cesf-exact failed with status ${rc}")
endif()
execute_process(COMMAND ${PYTHON} ${SRC}/tests/scripts/check_exact.py ${WORK} 200 501
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_exact.py failed")
endif()
