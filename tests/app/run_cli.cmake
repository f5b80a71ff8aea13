# `ssfsrvm run`: a short quasi-static run writes traces.csv and summary.json; bad keys and values are
# exit code 2 with file:line or the option; SIGTERM stops a run and keeps its trace and summary.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(CASE ${SRC}/assets/cases/default_roll_decay.toml)
set(quick --set numerics.station_model=quasi-static --set stations.count=10 --set numerics.dt=0.02)

execute_process(COMMAND ${EXE} run ${CASE} ${quick} --set numerics.t_end=0.4 --set output.vorticity_stations=[0.5]
                        --set output.vorticity_times=[0.2] --out ${WORK}/ok
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "run: exit code ${rc}: ${err}")
endif()
file(STRINGS ${WORK}/ok/traces.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 22)  # header, t = 0 and 20 steps
  message(SEND_ERROR "run: traces.csv has ${n} lines, expected 22")
endif()
list(GET rows 0 header)
if(NOT header MATCHES "^t,sway,heave,roll,pitch,sway_rate,heave_rate,roll_rate,pitch_rate,F_sway,F_heave,M_roll,M_pitch")
  message(SEND_ERROR "run: traces.csv header '${header}'")
endif()
file(READ ${WORK}/ok/summary.json summary)
string(JSON status GET "${summary}" status)
string(JSON origin GET "${summary}" parameters 0 origin)
if(NOT status STREQUAL "finished")
  message(SEND_ERROR "run: summary status '${status}'")
endif()
file(GLOB vti ${WORK}/ok/vorticity_*_000010.vti)
if(NOT vti)
  message(SEND_ERROR "run: no vorticity image at step 10")
endif()
if(NOT err MATCHES "ETA")
  message(SEND_ERROR "run: no progress line with ETA on stderr: ${err}")
endif()

expect_bad(run_unknown_set "numerics.time_step" run ${CASE} --set numerics.time_step=1 --out ${WORK}/bad)
expect_bad(run_bad_range "numerics.dt" run ${CASE} --set numerics.dt=-1 --out ${WORK}/bad)
expect_bad(run_no_out "--out" run ${CASE})
file(WRITE ${WORK}/bad.toml "[numerics]\ndt = 0.01\nsteps = 3\n")
expect_bad(run_unknown_key_line "bad.toml:3" run ${WORK}/bad.toml --out ${WORK}/bad)
file(WRITE ${WORK}/heeled.toml "[condition]\nheel = 5\n")
expect_bad(run_heeled_calm "condition.heel" run ${WORK}/heeled.toml --out ${WORK}/bad)

# A time step above the free-surface stability limit is refused at the start, with the limit.
expect_bad(run_dt_above_limit "numerics.dt: dt = 0.2 s is above the stability limit [0-9.]+ s of the explicit free-surface step"
           run ${CASE} --set numerics.dt=0.2 --out ${WORK}/bad)

# No roll inertia and no added mass: eq. (4) is singular from the start; a fault before the first step
# is the case's fault (exit 2), named as such.
expect_bad(run_singular_inertia "the initial state: numerical fault at step 0, t = 0 s: non-finite body acceleration"
           run ${CASE} ${quick} --set condition.kxx=0 --set numerics.added_mass=false --out ${WORK}/bad)

# SIGTERM: a long run stopped after 3 s keeps every step it made, says so in the summary and writes
# a checkpoint (periodic ones are off here: the one there is the stop's) that --resume reads.
execute_process(COMMAND timeout -s TERM 3 ${EXE} run ${CASE} ${quick} --set numerics.t_end=100000
                        --set numerics.checkpoint_every=0 --out ${WORK}/term
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(STRINGS ${WORK}/term/traces.csv rows)
list(LENGTH rows n)
file(READ ${WORK}/term/summary.json summary)
string(JSON status GET "${summary}" status)
string(JSON ck_step ERROR_VARIABLE no_ck GET "${summary}" checkpoint step)
math(EXPR last_step "${n} - 2")  # header and t = 0
if(n LESS 3 OR NOT status STREQUAL "stopped")
  message(SEND_ERROR "run SIGTERM: ${n} trace lines, status '${status}' (exit ${rc}: ${err})")
elseif(NOT EXISTS ${WORK}/term/checkpoint.bin OR no_ck OR NOT ck_step EQUAL last_step)
  message(SEND_ERROR "run SIGTERM: no checkpoint of the last step ${last_step} (summary: checkpoint step '${ck_step}')")
else()
  message(STATUS "ok run_sigterm: ${n} trace lines kept, checkpoint at step ${ck_step}, exit ${rc}")
endif()
# Resumed to just after the stop: one more step (the stop's case had t_end = 100000: brought in).
math(EXPR next_lines "${n} + 1")
math(EXPR half_steps "2 * ${ck_step} + 1")  # t_end = (step + 1/2) dt, dt = 0.02 s
execute_process(COMMAND ${EXE} run --resume ${WORK}/term --set numerics.t_end=${half_steps}e-2 --quiet
  RESULT_VARIABLE rc ERROR_VARIABLE err)
file(STRINGS ${WORK}/term/traces.csv rows)
list(LENGTH rows n2)
if(NOT rc EQUAL 0 OR NOT n2 EQUAL next_lines)
  message(SEND_ERROR "run SIGTERM resume: exit ${rc}, ${n2} lines (expected ${next_lines}): ${err}")
endif()
