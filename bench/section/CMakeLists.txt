# The cost of a station's section change (a fresh boundary solver) against its parts.
add_executable(bench_boundary_solve bench_boundary_solve.cpp)
target_link_libraries(bench_boundary_solve PRIVATE ssfsrvm_solver ssfsrvm_warnings)
# Where a viscous station's blobs accumulate and what the population control removes (issue 4, 5).
add_executable(bench_population bench_population.cpp)
target_link_libraries(bench_population PRIVATE ssfsrvm_solver ssfsrvm_warnings)
target_include_directories(bench_population PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# The element treecode of CauchySolver::velocityAt at a station's blobs, one and four solutions.
add_executable(bench_cauchy_velocity bench_cauchy_velocity.cpp)
target_link_libraries(bench_cauchy_velocity PRIVATE ssfsrvm_solver ssfsrvm_warnings)
target_include_directories(bench_cauchy_velocity PRIVATE ${CMAKE_SOURCE_DIR}/tests)
