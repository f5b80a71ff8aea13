# Bench programs (issue 5) still run on the present solver: short runs, not timings (speed is
# measured by the programs themselves, bench/README.md). bench_station_step exits 1 when the blob
# record it writes no longer matches StationVortices::save; bench_roll_cycle and bench_stations
# exit 1 on bad input or (bench_stations) when 1 and all threads give different traces.
if(SSFSRVM_BUILD_BENCH)
  add_test(NAME bench_station_step_runs COMMAND $<TARGET_FILE:bench_station_step> --fast-only 300)
  set_tests_properties(bench_station_step_runs PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "[0-9]+ blobs: fast step [0-9.]+ s")
  add_test(NAME bench_roll_cycle_viscous_runs
           COMMAND $<TARGET_FILE:bench_roll_cycle> --viscous-only --viscous-steps 4 --set numerics.t_end=0.1 --json)
  set_tests_properties(bench_roll_cycle_viscous_runs PROPERTIES LABELS bench
                       PASS_REGULAR_EXPRESSION "\"viscous_blobs_at_end\": [1-9][0-9]*")
  add_test(NAME bench_roll_cycle_refuses_unknown_argument COMMAND $<TARGET_FILE:bench_roll_cycle> --stepz 4)
  set_tests_properties(bench_roll_cycle_refuses_unknown_argument PROPERTIES LABELS bench WILL_FAIL TRUE)
  # bench_cauchy_velocity exits 1 (and prints no JSON) when its errors against the direct sums exceed
  # 1e-6 or the element treecode's one- and four-solution calls differ.
  add_test(NAME bench_cauchy_velocity_runs COMMAND $<TARGET_FILE:bench_cauchy_velocity> 500 --repeats 1 --json)
  set_tests_properties(bench_cauchy_velocity_runs PROPERTIES LABELS bench
                       PASS_REGULAR_EXPRESSION "\"rel_l2_error\":[0-9.e+-]+}.*\"potential\":\\[{\"blobs\":500")
  add_test(NAME bench_stations_same_trace COMMAND $<TARGET_FILE:bench_stations> 4 --json)
  set_tests_properties(bench_stations_same_trace PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"same_trace\": true")
endif()
