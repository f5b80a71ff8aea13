# `ssfsrvm run --resume`: a flow-station run killed with SIGKILL after it wrote a checkpoint, then
# resumed, gives traces.csv byte for byte as the run that was not interrupted (the lines the killed
# run wrote after its checkpoint are dropped); bad checkpoints and changed keys are exit code 2.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(CASE ${SRC}/assets/cases/default_roll_decay.toml)
# Five coarse flow stations: about 200 steps per second on one core.
set(small --set stations.count=5 --set numerics.body_panels=40 --set numerics.checkpoint_every=0.2 --quiet)

execute_process(COMMAND ${EXE} run ${CASE} ${small} --set numerics.t_end=4 --out ${WORK}/ref
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/ref/checkpoint.bin)
  message(FATAL_ERROR "resume: the reference run failed (exit ${rc}): ${err}")
endif()

# The run to kill: far longer than the reference, so that it is still running when killed.
string(REPLACE ";" " " small_args "${small}")
execute_process(COMMAND sh -c "'${EXE}' run '${CASE}' ${small_args} --set numerics.t_end=1000 --out '${WORK}/kill' >'${WORK}/kill.log' 2>&1 & echo $!"
  OUTPUT_VARIABLE pid OUTPUT_STRIP_TRAILING_WHITESPACE)
set(waited 0)
while(NOT EXISTS ${WORK}/kill/checkpoint.bin AND waited LESS 1200)  # 60 s at most
  execute_process(COMMAND sleep 0.05)
  math(EXPR waited "${waited} + 1")
endwhile()
if(NOT EXISTS ${WORK}/kill/checkpoint.bin)
  execute_process(COMMAND kill -KILL ${pid})
  message(FATAL_ERROR "resume: no checkpoint after 60 s")
endif()
# Lines after the first checkpoint (step 20: header, t = 0 and 20 steps), to be dropped on resume.
set(n_rows 0)
while(n_rows LESS 26 AND waited LESS 2400)
  execute_process(COMMAND sleep 0.02)
  math(EXPR waited "${waited} + 1")
  file(STRINGS ${WORK}/kill/traces.csv rows)
  list(LENGTH rows n_rows)
endwhile()
execute_process(COMMAND kill -KILL ${pid} RESULT_VARIABLE krc)
if(NOT krc EQUAL 0)
  message(FATAL_ERROR "resume: the run to kill (pid ${pid}) had ended by itself")
endif()
execute_process(COMMAND sleep 0.2)
file(STRINGS ${WORK}/kill/traces.csv killed_rows)
list(LENGTH killed_rows n_killed)

execute_process(COMMAND ${EXE} run --resume ${WORK}/kill --set numerics.t_end=4 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resume: exit ${rc}: ${err}")
endif()
string(REGEX MATCH "resuming [^\n]* at step ([0-9]+)" m "${err}")
set(step ${CMAKE_MATCH_1})
if(NOT step OR step GREATER_EQUAL 400)
  message(SEND_ERROR "resume: resumed at step '${step}' (of 400): the test did not cut the run (${err})")
endif()
math(EXPR at_checkpoint "${step} + 2")
if(n_killed LESS_EQUAL at_checkpoint)
  message(STATUS "note: killed right at a checkpoint (${n_killed} lines): no lines to drop this time")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/ref/traces.csv ${WORK}/kill/traces.csv RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(SEND_ERROR "resume: traces.csv after kill and resume differs from the uninterrupted run's")
else()
  message(STATUS "ok run_resume: killed with ${n_killed} trace lines, resumed at step ${step}, traces identical")
endif()
file(READ ${WORK}/kill/summary.json summary)
string(JSON status GET "${summary}" status)
string(JSON from GET "${summary}" resumed_from step)
if(NOT status STREQUAL "finished" OR NOT from EQUAL step)
  message(SEND_ERROR "resume: summary status '${status}', resumed_from step '${from}'")
endif()

# A finished run goes on from its final checkpoint: to 4 s in two legs is the same as in one.
execute_process(COMMAND ${EXE} run ${CASE} ${small} --set numerics.t_end=2.5 --out ${WORK}/legs RESULT_VARIABLE rc1)
execute_process(COMMAND ${EXE} run --resume ${WORK}/legs --set numerics.t_end=4 --quiet RESULT_VARIABLE rc2)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/ref/traces.csv ${WORK}/legs/traces.csv RESULT_VARIABLE diff)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0 OR NOT diff EQUAL 0)
  message(SEND_ERROR "resume: a finished run continued (exit ${rc1}, ${rc2}) does not match the run in one leg")
endif()

# Bad checkpoints and what may not change.
file(MAKE_DIRECTORY ${WORK}/empty ${WORK}/foreign ${WORK}/short ${WORK}/version)
expect_bad(resume_absent "empty/checkpoint.bin: no checkpoint there" run --resume ${WORK}/empty)
file(WRITE ${WORK}/foreign/checkpoint.bin "t,roll\n0,0\n")
expect_bad(resume_foreign "foreign/checkpoint.bin: not an ssfsrvm checkpoint" run --resume ${WORK}/foreign)
execute_process(COMMAND sh -c "head -c 5000 '${WORK}/ref/checkpoint.bin' > '${WORK}/short/checkpoint.bin'")
expect_bad(resume_truncated "short/checkpoint.bin: truncated checkpoint" run --resume ${WORK}/short)
# Version 99 in the 4 bytes after the magic.
execute_process(COMMAND sh -c "{ head -c 8 '${WORK}/ref/checkpoint.bin'; printf 'c\\000\\000\\000'; tail -c +13 '${WORK}/ref/checkpoint.bin'; } > '${WORK}/version/checkpoint.bin'")
expect_bad(resume_version "version/checkpoint.bin: checkpoint format version 99, this program reads version 1"
           run --resume ${WORK}/version)
expect_bad(resume_changed_dt "--set: numerics.dt cannot change on --resume" run --resume ${WORK}/ref --set numerics.dt=0.005)
expect_bad(resume_and_case "--resume: give a case file or --resume DIR, not both" run ${CASE} --resume ${WORK}/ref)

# SIGUSR1: a checkpoint on request, and the run goes on (periodic checkpoints off).
execute_process(COMMAND sh -c "'${EXE}' run '${CASE}' --set numerics.station_model=quasi-static --set stations.count=10 --set numerics.dt=0.02 --set numerics.t_end=100000 --set numerics.checkpoint_every=0 --quiet --out '${WORK}/usr1' >'${WORK}/usr1.log' 2>&1 & echo $!"
  OUTPUT_VARIABLE pid OUTPUT_STRIP_TRAILING_WHITESPACE)
set(n_rows 0)
set(waited 0)
while(n_rows LESS 6 AND waited LESS 1500)  # the handler is in place once lines come
  execute_process(COMMAND sleep 0.02)
  math(EXPR waited "${waited} + 1")
  if(EXISTS ${WORK}/usr1/traces.csv)
    file(STRINGS ${WORK}/usr1/traces.csv rows)
    list(LENGTH rows n_rows)
  endif()
endwhile()
set(had_checkpoint_before FALSE)
if(EXISTS ${WORK}/usr1/checkpoint.bin)
  set(had_checkpoint_before TRUE)
endif()
execute_process(COMMAND kill -USR1 ${pid})
set(waited 0)
while(NOT EXISTS ${WORK}/usr1/checkpoint.bin AND waited LESS 1500)
  execute_process(COMMAND sleep 0.02)
  math(EXPR waited "${waited} + 1")
endwhile()
execute_process(COMMAND kill -0 ${pid} RESULT_VARIABLE alive)
execute_process(COMMAND kill -TERM ${pid})
set(waited 0)
set(gone 0)
while(gone EQUAL 0 AND waited LESS 1500)
  execute_process(COMMAND sleep 0.02)
  math(EXPR waited "${waited} + 1")
  execute_process(COMMAND kill -0 ${pid} RESULT_VARIABLE gone ERROR_QUIET)
endwhile()
if(had_checkpoint_before OR NOT EXISTS ${WORK}/usr1/checkpoint.bin OR NOT alive EQUAL 0)
  message(SEND_ERROR "SIGUSR1: a checkpoint before the signal: ${had_checkpoint_before}; none after it, or the "
                     "run ended by it (kill -0 after it: ${alive})")
else()
  message(STATUS "ok run_sigusr1: a checkpoint on request, the run went on until SIGTERM")
endif()

# A hull mesh file changed since the checkpoint is refused.
set(box_faces "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n")
file(WRITE ${WORK}/box.obj "v 0 -0.2 0\nv 3 -0.2 0\nv 0 0.2 0\nv 3 0.2 0\nv 0 -0.2 0.3\nv 3 -0.2 0.3\nv 0 0.2 0.3\nv 3 0.2 0.3\n${box_faces}")
execute_process(COMMAND ${EXE} run --set hull.file=${WORK}/box.obj --set condition.draft=0.15 --set condition.kg=0.1
                        --set numerics.station_model=quasi-static --set stations.count=6 --set numerics.dt=0.02
                        --set numerics.t_end=0.1 --quiet --out ${WORK}/box
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "resume: the box run failed (exit ${rc}): ${err}")
endif()
file(WRITE ${WORK}/box.obj "v 0 -0.2 0\nv 3.1 -0.2 0\nv 0 0.2 0\nv 3.1 0.2 0\nv 0 -0.2 0.3\nv 3.1 -0.2 0.3\nv 0 0.2 0.3\nv 3.1 0.2 0.3\n${box_faces}")
expect_bad(resume_hull_changed "box/checkpoint.bin: the checkpoint was computed with another hull mesh than .*box.obj is now"
           run --resume ${WORK}/box --set numerics.t_end=0.2)
