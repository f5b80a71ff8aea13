# `ssfsrvm section forced|decay`: a quick forced run with --json, and bad input (exit code 2, one line
# on stderr naming the option and the problem).
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

# A coarse, short run: only the interface is checked here (the numbers are checked in test_solver_section).
set(quick --cycles 8 --points-per-wavelength 16 --steps-per-period 30 --panels 40)
execute_process(COMMAND ${EXE} section forced --shape circle --radius 1 --mode heave --amplitude 0.01 --period 2 ${quick} --json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "section forced: exit code ${rc}: ${err}")
else()
  foreach(key a_inf added_mass damping damping_energy omega_rad_s wavelength_m)
    string(JSON v ERROR_VARIABLE jerr GET "${out}" ${key})
    if(jerr)
      message(SEND_ERROR "section forced --json: no key ${key}: ${jerr}")
    endif()
  endforeach()
  string(JSON a22 GET "${out}" a_inf 1 1)
  # rho pi a^2 / 2 = 1570.8 in deep water; the run's finite depth (4 radii) and coarse mesh add a few %.
  if(a22 LESS 1500 OR a22 GREATER 1750)
    message(SEND_ERROR "section forced: a_inf[1][1] = ${a22}, expected about 1571..1660")
  else()
    message(STATUS "ok section forced: a_inf heave ${a22}")
  endif()
endif()
execute_process(COMMAND ${EXE} section forced --shape lewis --beam 2 --draft 1 --sigma 0.9 --mode sway --amplitude 0.01 --period 2 ${quick}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "a_inf")
  message(SEND_ERROR "section forced lewis: exit code ${rc}: ${err}")
endif()

expect_bad(section_no_draft "--draft: the rectangle needs a draft" section forced --shape rectangle --beam 2 --amplitude 0.01 --period 2)
expect_bad(section_bad_radius "--radius: must be positive" section forced --shape circle --radius -1 --amplitude 0.01 --period 2)
expect_bad(section_keel_below_bottom "--depth: the bottom .* does not clear the keel" section forced --shape rectangle --beam 2 --draft 1 --depth 0.9 --amplitude 0.01 --period 2)
expect_bad(section_bad_lewis "--sigma: no valid Lewis form" section forced --shape lewis --beam 2 --draft 1 --sigma 0.2 --amplitude 0.01 --period 2)
expect_bad(section_bad_mode "--mode" section forced --shape circle --mode pitch --amplitude 0.01 --period 2)
expect_bad(section_bad_amplitude "--amplitude: must be positive" section forced --shape circle --amplitude 0 --period 2)
expect_bad(section_bilge "--bilge-radius" section forced --shape rectangle --beam 2 --draft 1 --bilge-radius 1.5 --amplitude 0.01 --period 2)
expect_bad(section_decay_no_kg "--kg: give the height of G" section decay --shape circle --gyradius 0.3)
expect_bad(section_decay_unstable "--kg: the section is unstable" section decay --shape rectangle --beam 0.5 --draft 1 --kg 1.5 --gyradius 0.3)

# `section cylinder`: a very short, coarse run checks the interface (the numbers: test_solver_section_vortex_validation).
execute_process(COMMAND ${EXE} section cylinder --re 550 --t-end 1.5 --seeds 1 --panels 64 --dt 0.05 --t-step 0.5 --json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "section cylinder: exit code ${rc}: ${err}")
else()
  foreach(key T cd_mean cd_std panels dt core circulation_residual)
    string(JSON v ERROR_VARIABLE jerr GET "${out}" ${key})
    if(jerr)
      message(SEND_ERROR "section cylinder --json: no key ${key}: ${jerr}")
    endif()
  endforeach()
endif()
expect_bad(section_cylinder_panels "--panels: must be even" section cylinder --re 550 --panels 33)
expect_bad(section_cylinder_re "--re: must be positive" section cylinder --re -5)

# `section cylinder --wall-layer sheets`: the sheet layer runs, says so in the JSON and keeps Kelvin.
execute_process(COMMAND ${EXE} section cylinder --re 550 --t-end 1.5 --seeds 1 --panels 64 --dt 0.05 --t-step 0.5 --wall-layer sheets --json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "section cylinder --wall-layer sheets: exit code ${rc}: ${err}")
else()
  string(JSON layer GET "${out}" wall_layer)
  string(JSON sheet_count GET "${out}" sheets_end)
  string(JSON residual GET "${out}" circulation_residual)
  # CMake compares no floats: a residual below 1e-10 in magnitude prints as 0.0 or with an exponent e-10 and down.
  string(REGEX MATCH "(^-?0\\.0$)|(e-(1[0-9]|[2-9][0-9]|[1-9][0-9][0-9])$)" small "${residual}")
  if(NOT layer MATCHES "^sheets$" OR sheet_count LESS 1 OR NOT small)
    message(SEND_ERROR "section cylinder --wall-layer sheets: wall_layer ${layer}, ${sheet_count} sheets, residual ${residual}")
  endif()
endif()
expect_bad(section_cylinder_layer "--wall-layer: .*must be \"blobs\" or \"sheets\"" section cylinder --re 550 --wall-layer sheet)
expect_bad(section_oscillating_layer "--wall-layer: .*must be \"blobs\" or \"sheets\"" section oscillating-cylinder --wall-layer none)
