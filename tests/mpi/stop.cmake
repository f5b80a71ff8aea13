# SIGTERM to mpirun stops every rank after the same step (StationShare::agreeStop): the summary says
# "stopped" and the trace ends at that step, consistently (every line whole, the last one the summary's step).
# -DEXE -DCASE -DLAUNCH (|-separated, ending with the -np flag) -DWORK
string(REPLACE "|" ";" launch "${LAUNCH}")
list(JOIN launch " " launch_sh)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(script "${launch_sh} 2 '${EXE}' run '${CASE}' --set stations.count=6 --set numerics.t_end=300 --out '${WORK}/out' --quiet > '${WORK}/log' 2>&1 &
pid=$!
n=0
while [ $n -lt 300 ]; do
  if [ -f '${WORK}/out/traces.csv' ] && [ $(wc -l < '${WORK}/out/traces.csv') -gt 50 ]; then break; fi
  sleep 0.1; n=$((n + 1))
done
kill -TERM $pid
wait $pid
echo \"mpirun exit $?\"")
execute_process(COMMAND sh -c "${script}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
file(READ ${WORK}/log log)
message(STATUS "${out}${log}")
if(NOT EXISTS ${WORK}/out/summary.json)
  message(FATAL_ERROR "no summary.json after SIGTERM under mpirun\n${log}")
endif()
file(READ ${WORK}/out/summary.json summary)
string(JSON status GET "${summary}" status)
string(JSON steps GET "${summary}" steps)
if(NOT status STREQUAL "stopped")
  message(FATAL_ERROR "status ${status}, expected stopped")
endif()
# (No check of rank 0's announcement: when another rank takes the signal first, the agreed stop can
# end the run before rank 0's own signal arrives; the summary and the trace are what must agree.)
file(STRINGS ${WORK}/out/traces.csv lines)
list(LENGTH lines n)
math(EXPR expected "${steps} + 2")  # header, t = 0, one line a step
if(NOT n EQUAL expected)
  message(FATAL_ERROR "traces.csv has ${n} lines, the summary's ${steps} steps need ${expected}")
endif()
