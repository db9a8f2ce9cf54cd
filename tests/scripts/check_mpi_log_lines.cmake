# Under an MPI launcher with the output redirected, a run prints its log lines, not the
# progress bar (whose carriage returns would fill the file): runs `cesf run DECK` on two
# ranks with stdout captured and requires the first step's log line and no bar.
execute_process(COMMAND ${MPIEXEC} -n 2 --oversubscribe --allow-run-as-root ${CESF} run ${DECK}
                        --set grid.cells=[50] --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the run failed (${rc}):\n${out}\n${err}")
endif()
string(FIND "${out}" "[###" bar)
string(FIND "${out}" "ETA" eta)
if(NOT bar EQUAL -1 OR NOT eta EQUAL -1)
  message(FATAL_ERROR "the progress bar was drawn into redirected output:\n${out}")
endif()
string(REGEX MATCH "\n +1 +[0-9.e+-]+ +[0-9.e+-]+ +0\\.8000" line "${out}")
if(NOT line)
  message(FATAL_ERROR "no log line of step 1 in the output:\n${out}")
endif()
