# ctest driver: the run workbench under Xvfb runs a short synthetic case, saves a screenshot once
# the run has finished, and quits (exit 0: closed cleanly, worker joined). The screenshot must not
# be blank and must show each panel's typical colours; the same run rendered --headless (OSMesa)
# must give the same pixels outside the run panel (its steps/s and ETA are wall-clock values).
# Variables: XVFB_RUN, WORKBENCH, CHECKER, COMPARE, OUTDIR.
file(REMOVE_RECURSE "${OUTDIR}")
file(MAKE_DIRECTORY "${OUTDIR}")
set(case_args --synthetic --case-set synthetic.t_end=1 --case-set synthetic.step_delay_ms=1)
execute_process(
  COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x800x24" "${WORKBENCH}" ${case_args}
          --autostart --until-finished --frames 3 --no-input --screenshot "${OUTDIR}/window.png"
  RESULT_VARIABLE rc TIMEOUT 90)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ssfsrvm-workbench under xvfb-run failed: ${rc}")
endif()
# Layout at 1280x800, scale 1 (computeWorkbenchLayout): hull 8,8 512x288; run 8,304 512x200;
# case 8,512 512x280; section 528,8 744x368; traces 528,384 397x408; results 933,384 339x408.
execute_process(COMMAND "${CHECKER}" "${OUTDIR}/window.png" --width 1280 --height 800 --min-fraction 0.3
    --has 528,8,744,368,150,10,30    # section: positive blobs (red)
    --has 528,8,744,368,20,40,150    # section: negative blobs (blue)
    --has 528,384,397,408,204,51,26  # traces: the roll curve
    --has 8,8,512,288,26,102,115     # hull: station plane outlines
    --has 8,304,512,200,230,179,0    # run: the full progress bar
    --has 933,384,339,408,189,210,237  # results: the damping tables' header rows
    --has 8,512,512,280,152,186,225  # case: the Case / Hull tabs
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "screenshot check failed: ${rc}")
endif()
# The ship case (embedded default hull, quasi-static stations, 2 s) with the Hull tab open: the
# results panel's Ikeda estimate (worker thread) must have drawn its predicted decay into the roll
# plot, and the hull panel its tinted section rows.
execute_process(
  COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x800x24" "${WORKBENCH}" --case-set numerics.t_end=2
          --tab hull --autostart --until-finished --frames 30 --no-input --screenshot "${OUTDIR}/ship.png"
  RESULT_VARIABLE rc TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ssfsrvm-workbench (ship case) under xvfb-run failed: ${rc}")
endif()
execute_process(COMMAND "${CHECKER}" "${OUTDIR}/ship.png" --width 1280 --height 800 --min-fraction 0.3
    --has 528,440,397,80,13,115,51   # traces, roll plot: Ikeda's predicted decay (green, dashed)
    --has 528,440,397,80,204,51,26   # traces, roll plot: the computed roll
    --has 933,384,339,408,189,210,237  # results: the tables
    --has 8,512,512,280,242,217,153  # hull tab: tinted section rows
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ship screenshot check failed: ${rc}")
endif()
execute_process(COMMAND "${WORKBENCH}" ${case_args} --headless --every 0.5 --out "${OUTDIR}/headless"
  RESULT_VARIABLE rc TIMEOUT 90)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ssfsrvm-workbench --headless failed: ${rc}")
endif()
foreach(f frame_00000.png frame_00002.png section_00002.png traces_00002.png final.png traces.csv)
  if(NOT EXISTS "${OUTDIR}/headless/${f}")
    message(FATAL_ERROR "--headless did not write ${f}")
  endif()
endforeach()
execute_process(COMMAND "${COMPARE}" "${OUTDIR}/window.png" "${OUTDIR}/headless/final.png"
    --tolerance 8 --max-fraction 0.002 --ignore 8,304,512,200
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "window and headless pictures differ")
endif()
