# ctest driver: run the workbench under Xvfb for a few frames, save a screenshot, check it.
# Variables: XVFB_RUN, WORKBENCH, CHECKER, OUT.
file(REMOVE "${OUT}")
execute_process(
  COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x800x24" "${WORKBENCH}" --hull-only --frames 5 --screenshot "${OUT}"
  RESULT_VARIABLE rc
  TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ssfsrvm-workbench under xvfb-run failed: ${rc}")
endif()
if(NOT EXISTS "${OUT}")
  message(FATAL_ERROR "no screenshot written to ${OUT}")
endif()
execute_process(COMMAND "${CHECKER}" "${OUT}" --width 1280 --height 800 --min-fraction 0.3 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "screenshot check failed: ${rc}")
endif()
