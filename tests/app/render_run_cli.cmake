# `ssfsrvm render-run`: a short run drawn off screen by the workbench's panels (no display).
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${EXE} render-run ${CASE} --set numerics.t_end=0.2 --every 0.1 --size 640x400 --out ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render-run: exit code ${rc}\n${out}\n${err}")
endif()
foreach(f frame_00000.png frame_00002.png section_00001.png traces_00001.png final.png traces.csv)
  if(NOT EXISTS ${WORK}/${f})
    message(FATAL_ERROR "render-run did not write ${f}:\n${out}\n${err}")
  endif()
endforeach()
file(SIZE ${WORK}/frame_00002.png size)
if(size LESS 20000)
  message(FATAL_ERROR "render-run wrote a suspiciously small frame (${size} bytes)")
endif()
# A bad key in --set is the workbench's input error, passed through with its exit code.
execute_process(COMMAND ${EXE} render-run ${CASE} --set numerics.no_such_key=1 --out ${WORK}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no_such_key")
  message(FATAL_ERROR "render-run with a bad key: exit code ${rc}, stderr: ${err}")
endif()
