# The random vortex method (solver/section/vortex): fast checks by default, the ensembles against
# published data in a second executable labelled validation.
ssfsrvm_add_gtest(test_solver_section_vortex
  SOURCES test_random_walk.cpp test_mapped_rvm.cpp test_station_vortices.cpp test_population.cpp test_forced_viscous.cpp
    test_open_water_wall_relation.cpp test_open_water_vortex_force.cpp test_oscillating_cylinder.cpp test_wall_sheets.cpp
  LIBS ssfsrvm_solver)
target_include_directories(test_solver_section_vortex PRIVATE ${CMAKE_SOURCE_DIR}/tests)

ssfsrvm_add_gtest(test_solver_section_vortex_validation
  SOURCES test_vortex_validation.cpp test_oscillating_cylinder_validation.cpp
  LIBS ssfsrvm_solver
  LABELS validation)
target_include_directories(test_solver_section_vortex_validation PRIVATE ${CMAKE_SOURCE_DIR}/tests)

# The convergence study of the impulsive cylinder (not a test; `--target bench_vortex_cylinder`).
add_executable(bench_vortex_cylinder EXCLUDE_FROM_ALL bench_vortex_cylinder.cpp)
target_link_libraries(bench_vortex_cylinder PRIVATE ssfsrvm_solver ssfsrvm_warnings)

# Forced roll of Ikeda's section A, the parts of the viscous wall load (not a test;
# `--target bench_viscous_roll_parts`, solver/section/README.md).
add_executable(bench_viscous_roll_parts EXCLUDE_FROM_ALL bench_viscous_roll_parts.cpp)
target_link_libraries(bench_viscous_roll_parts PRIVATE ssfsrvm_solver ssfsrvm_warnings)

# The station's wall relation against the impulse force of the open-water mapped solver (not a test;
# `--target bench_open_water_wall_relation`, solver/section/README.md).
add_executable(bench_open_water_wall_relation EXCLUDE_FROM_ALL bench_open_water_wall_relation.cpp)
target_link_libraries(bench_open_water_wall_relation PRIVATE ssfsrvm_solver ssfsrvm_warnings)

# The in-line oscillating cylinder against Dutsch et al. (1998) fig. 10 (not a test;
# `--target bench_oscillating_cylinder`).
add_executable(bench_oscillating_cylinder EXCLUDE_FROM_ALL bench_oscillating_cylinder.cpp)
target_link_libraries(bench_oscillating_cylinder PRIVATE ssfsrvm_solver ssfsrvm_warnings)

# The plate's Cd over KC (not a test; `--target bench_oscillating_plate`).
add_executable(bench_oscillating_plate EXCLUDE_FROM_ALL bench_oscillating_plate.cpp)
target_link_libraries(bench_oscillating_plate PRIVATE ssfsrvm_solver ssfsrvm_warnings)

# One flow station in a prescribed roll while its section deforms as a passing hull's does: the
# viscous forward-speed load against the inviscid one (not a test; `--target bench_deforming_roll`).
add_executable(bench_deforming_roll EXCLUDE_FROM_ALL bench_deforming_roll.cpp)
target_link_libraries(bench_deforming_roll PRIVATE ssfsrvm_solver ssfsrvm_warnings)

# The sheets on a deforming section (forward speed; deforming_roll.hpp).
ssfsrvm_add_gtest(test_solver_section_vortex_speed
  SOURCES test_station_vortices_speed.cpp
  LIBS ssfsrvm_solver)
target_include_directories(test_solver_section_vortex_speed PRIVATE ${CMAKE_SOURCE_DIR}/tests)

# A ship run with the potential flow's forward-speed terms in the inviscid planes' loads (not a test;
# `--target bench_ship_speed_terms`).
add_executable(bench_ship_speed_terms EXCLUDE_FROM_ALL bench_ship_speed_terms.cpp)
target_link_libraries(bench_ship_speed_terms PRIVATE ssfsrvm_solver ssfsrvm_warnings)

# The viscous station's mean sway force in beam waves with the sheet layer, part by part, and the
# earth-frame correction of the vortex-force load (issue 7; not a test; `--target bench_wave_drift`).
add_executable(bench_wave_drift EXCLUDE_FROM_ALL bench_wave_drift.cpp)
target_link_libraries(bench_wave_drift PRIVATE ssfsrvm_solver ssfsrvm_warnings)
target_include_directories(bench_wave_drift PRIVATE ${CMAKE_SOURCE_DIR}/tests)

# The sheet layer's vortex-force load in the station's earth-fixed domain (issue 7; the semicircle check).
ssfsrvm_add_gtest(test_solver_section_vortex_earth
  SOURCES test_station_vortices_earth.cpp
  LIBS ssfsrvm_solver)
target_include_directories(test_solver_section_vortex_earth PRIVATE ${CMAKE_SOURCE_DIR}/tests)
