# `ssfsrvm section oscillating-cylinder` and `ssfsrvm section plate` (issue 4): the interface on tiny,
# coarse runs (the numbers: test_solver_section_vortex_validation) and bad input. Included from
# tests/app/CMakeLists.txt (configure time), run by that test in script mode (cmake -P this file).
if(NOT CMAKE_SCRIPT_MODE_FILE)
  add_test(NAME oscillating_cli
    COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -P ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(oscillating_cli PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
  return()
endif()

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

execute_process(COMMAND ${EXE} section oscillating-cylinder --re 100 --kc 5 --panels 16 --steps-per-period 20 --cycles 2
                        --analysis 1 --seeds 1 --bins 10 --json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "section oscillating-cylinder: exit code ${rc}: ${err}")
else()
  foreach(key phase cd cd_std cd_impulse morison_cd morison_cm impulse_cd impulse_cm circulation_residual)
    string(JSON v ERROR_VARIABLE jerr GET "${out}" ${key})
    if(jerr)
      message(SEND_ERROR "section oscillating-cylinder --json: no key ${key}: ${jerr}")
    endif()
  endforeach()
  string(JSON bins LENGTH "${out}" cd)
  if(NOT bins EQUAL 10)
    message(SEND_ERROR "section oscillating-cylinder: ${bins} phase bins, asked for 10")
  endif()
endif()

execute_process(COMMAND ${EXE} section plate --kc-list 1 2 --panels 16 --cycles 2 --analysis 1 --seeds 1 --min-steps 20
                        --steps-per-kc 10 --json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "section plate: exit code ${rc}: ${err}")
else()
  foreach(key kc cd cd_std ca slope)
    string(JSON v ERROR_VARIABLE jerr GET "${out}" ${key})
    if(jerr)
      message(SEND_ERROR "section plate --json: no key ${key}: ${jerr}")
    endif()
  endforeach()
  string(JSON n LENGTH "${out}" cd)
  if(NOT n EQUAL 2)
    message(SEND_ERROR "section plate: ${n} Cd values for 2 KC")
  endif()
endif()

expect_bad(oscillating_kc "--kc: must be positive" section oscillating-cylinder --kc 0)
expect_bad(oscillating_bins "--bins: must divide the steps per period" section oscillating-cylinder --steps-per-period 100 --bins 30)
expect_bad(oscillating_cycles "--cycles: need more cycles" section oscillating-cylinder --cycles 2 --analysis 2)
expect_bad(plate_panels "--panels: must be even" section plate --panels 33)
expect_bad(plate_kc "--kc: must be positive" section plate --kc-list 0 --panels 16)
