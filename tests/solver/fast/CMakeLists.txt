ssfsrvm_add_gtest(test_solver_fast
  SOURCES test_direct.cpp test_fmm.cpp test_velocity.cpp test_potential.cpp test_boundary_solve.cpp test_treecode.cpp
  LIBS ssfsrvm_solver
  LABELS fast)
target_include_directories(test_solver_fast PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
