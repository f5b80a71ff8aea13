# Side-by-side benchmark of the fast vortex-velocity summation (prints ratios; --json for CI).
add_executable(bench_fast bench_fast.cpp)
target_link_libraries(bench_fast PRIVATE ssfsrvm_solver ssfsrvm_warnings)
