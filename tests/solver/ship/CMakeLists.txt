ssfsrvm_add_gtest(test_solver_ship SOURCES test_equation_of_motion.cpp test_planes.cpp test_ship_run.cpp LIBS ssfsrvm_solver)
# With the free-surface flow station: tens of seconds, so in the validation set.
ssfsrvm_add_gtest(test_solver_ship_flow SOURCES test_ship_flow.cpp LIBS ssfsrvm_solver LABELS validation)
