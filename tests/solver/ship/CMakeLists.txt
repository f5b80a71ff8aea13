ssfsrvm_add_gtest(test_solver_ship SOURCES test_equation_of_motion.cpp test_planes.cpp test_ship_run.cpp test_shallow_outer.cpp LIBS ssfsrvm_solver)
# With the free-surface flow station: tens of seconds, so in the validation set.
ssfsrvm_add_gtest(test_solver_ship_flow SOURCES test_ship_flow.cpp LIBS ssfsrvm_solver LABELS validation)
target_include_directories(test_solver_ship_flow PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_solver_ship_flow PRIVATE SSFSRVM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The ship case (solver/cases/ship_case): its source is with the case tests.
ssfsrvm_add_gtest(test_solver_ship_case SOURCES ../cases/test_ship_case.cpp LIBS ssfsrvm_solver)
target_include_directories(test_solver_ship_case PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_solver_ship_case PRIVATE SSFSRVM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Checkpoints (save, restore, bit-for-bit resume) and numerical faults of the driver: seconds.
ssfsrvm_add_gtest(test_solver_ship_checkpoint SOURCES test_ship_checkpoint.cpp LIBS ssfsrvm_solver)
# Captive motion: prescribed sway and yaw (the PMM of seed 001), the lever's rate at speed: seconds.
ssfsrvm_add_gtest(test_solver_ship_captive SOURCES test_captive.cpp LIBS ssfsrvm_solver)
# A PMM test as a case ([pmm] keys): end to end on a cylinder with a closed-form answer; seconds.
ssfsrvm_add_gtest(test_solver_ship_pmm_run SOURCES test_pmm_run.cpp LIBS ssfsrvm_solver)
# Seed 001 test D (the DTC in shallow water) against its measurements: errors held at the committed
# figures (minutes; the DTC mesh from ../shared/data).
ssfsrvm_add_gtest(test_solver_ship_pmm_dtc SOURCES test_pmm_dtc.cpp LIBS ssfsrvm_solver LABELS validation data)
target_include_directories(test_solver_ship_pmm_dtc PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_solver_ship_pmm_dtc PRIVATE SSFSRVM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Straight-run sinkage and trim: the readers (MASHCON records, run output), steady means; milliseconds.
ssfsrvm_add_gtest(test_solver_ship_straight_run SOURCES test_straight_run.cpp LIBS ssfsrvm_solver)
# MASHCON C1 and C2 (the DTC straight in shallow water) against the measured means, errors held at
# the committed figures; and seed 001's depth trends over a cheap matrix D-G (minutes; data).
ssfsrvm_add_gtest(test_solver_ship_straight_run_dtc SOURCES test_straight_run_dtc.cpp LIBS ssfsrvm_solver LABELS validation data)
target_include_directories(test_solver_ship_straight_run_dtc PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_solver_ship_straight_run_dtc PRIVATE SSFSRVM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
ssfsrvm_add_gtest(test_solver_ship_pmm_trends_dtc SOURCES test_pmm_trends_dtc.cpp LIBS ssfsrvm_solver LABELS validation data)
target_include_directories(test_solver_ship_pmm_trends_dtc PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_solver_ship_pmm_trends_dtc PRIVATE SSFSRVM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
