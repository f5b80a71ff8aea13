# The commands on good input: exit code 0 and the files and keys they promise.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run name)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit code ${rc}\n${out}\n${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
endfunction()

foreach(cmd report hydrostatics slice render)
  run(help_${cmd} ${cmd} --help)
endforeach()

run(report report --out ${WORK}/report --width 800 --height 500)
foreach(f hull.png hydrostatics.csv gz.csv stations.csv summary.json)
  if(NOT EXISTS ${WORK}/report/${f})
    message(FATAL_ERROR "report did not write ${f}")
  endif()
endforeach()
if(NOT OUT MATCHES "wrote .*hull.png")
  message(FATAL_ERROR "report does not say where it wrote: ${OUT}")
endif()

run(render render --stations 9 --out ${WORK}/hull.png --width 640 --height 400)
file(SIZE ${WORK}/hull.png png_size)
if(png_size LESS 10000)
  message(FATAL_ERROR "render wrote a suspiciously small PNG (${png_size} bytes)")
endif()

# A hull of one's own without a draft is drawn dry (stations over its length, no waterline).
file(WRITE ${WORK}/box.obj "v 0 -0.5 0\nv 4 -0.5 0\nv 0 0.5 0\nv 4 0.5 0\nv 0 -0.5 1\nv 4 -0.5 1\nv 0 0.5 1\nv 4 0.5 1\nf 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n")
run(render_dry render --hull ${WORK}/box.obj --stations 5 --out ${WORK}/box.png --width 640 --height 400)
if(NOT EXISTS ${WORK}/box.png)
  message(FATAL_ERROR "render without a draft wrote no PNG")
endif()

run(slice slice --stations 5 --out ${WORK}/st.csv --json)
string(JSON n LENGTH "${OUT}" stations)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "slice --json lists ${n} stations, expected 5")
endif()

# A case file with flags and --set on top of it: the later source wins.
file(WRITE ${WORK}/case.toml "[condition]\ndraft = 0.12\nkg = 0.10\n[fluid]\nrho = 1025.0\n")
run(case_json hydrostatics ${WORK}/case.toml --kg 0.14 --set condition.draft=0.125 --json)
string(JSON draft GET "${OUT}" draft_m)
string(JSON kg GET "${OUT}" kg_m)
string(JSON rho GET "${OUT}" rho_kg_m3)
if(NOT draft EQUAL 0.125 OR NOT kg EQUAL 0.14 OR NOT rho EQUAL 1025)
  message(FATAL_ERROR "case file / flag / --set precedence wrong: draft ${draft}, kg ${kg}, rho ${rho}")
endif()

# The shipped example case, with its mesh path pointed at the data set.
if(EXISTS ${DATA}/hulls/DTC-scaled.stl.gz)
  run(example_case hydrostatics ${CMAKE_CURRENT_LIST_DIR}/../../assets/cases/dtc_mashcon_hull.toml
      --set hull.file=${DATA}/hulls/DTC-scaled.stl.gz --json)
  string(JSON vol GET "${OUT}" volume_m3)
  # Seed 001, Table 2: 0.2458 m^3 for the 1:89.11 model; 1% as the foundation issue asks.
  if(vol LESS 0.2433 OR vol GREATER 0.2483)
    message(FATAL_ERROR "DTC at 1:89.11: volume ${vol} m^3 is not within 1% of 0.2458 m^3")
  endif()
endif()

# The foundation issue's done-when: hydrostatics of the DTC mesh as JSON.
if(EXISTS ${DATA}/hulls/DTC-scaled.stl.gz)
  run(dtc_json hydrostatics --hull ${DATA}/hulls/DTC-scaled.stl.gz --draft 0.244 --kg 0.2 --json)
  foreach(key volume_m3 lcb_m kb_m gm_m)
    string(JSON v GET "${OUT}" ${key})
    message(STATUS "DTC ${key} = ${v}")
  endforeach()
  string(JSON vol GET "${OUT}" volume_m3)
  if(vol LESS 0.819 OR vol GREATER 0.836)
    message(FATAL_ERROR "DTC volume ${vol} m^3 is not within 1% of 0.8274 m^3")
  endif()
endif()

# PMM analysis of a synthetic pure-sway record whose derivatives are known (see the file's header):
# the text output rounds to 5 decimals, so an exact analysis prints the table values themselves.
set(pmm_args analyze pmm ${CMAKE_CURRENT_LIST_DIR}/data/pmm_sway_synthetic.csv --u 0.599 --ymax 0.2 --period 20
    --lpp 3.984 --draft 0.163 --heave-column heave --pitch-column pitch)
run(analyze_pmm ${pmm_args})
foreach(expect "Yv +-0\\.21860" "Yvdot +-0\\.14610" "Nv +-0\\.12140" "Nvdot +0\\.00750" "sinkage +-0\\.004833" "trim +-0\\.001464")
  if(NOT OUT MATCHES "${expect}")
    message(FATAL_ERROR "analyze pmm: expected '${expect}' in\n${OUT}")
  endif()
endforeach()
run(analyze_pmm_json ${pmm_args} --json)
foreach(key Yv Yvdot Nv Nvdot sinkage trim periods)
  string(JSON v ERROR_VARIABLE e GET "${OUT}" ${key})
  if(e)
    message(FATAL_ERROR "analyze pmm --json: no '${key}'\n${OUT}")
  endif()
endforeach()

# Ikeda's B1, B2 as a predicted decay, read back by the decay analyser (the overlay of issue 10): the
# default hull (GM 0.040 m, kxx 0.4 B by default) rolls with T = 2 pi kxx / sqrt(g GM) = 1.597 s.
run(ikeda_decay ikeda --kg 0.147 --sweep 4:4:16 --ikeda-stations 21 --decay-out ${WORK}/ikeda_decay.csv)
if(NOT EXISTS ${WORK}/ikeda_decay.csv)
  message(FATAL_ERROR "ikeda --decay-out wrote nothing")
endif()
run(analyze_ikeda_decay analyze decay ${WORK}/ikeda_decay.csv --time-column t_s --roll-column roll_deg --roll-unit deg)
if(NOT OUT MATCHES "period \\(mean, damped\\) +1\\.59[5-9]")
  message(FATAL_ERROR "the predicted decay's period is not 1.597 s:\n${OUT}")
endif()
