# Side-by-side benchmark of the fast vortex-velocity summation (prints ratios; --json for CI).
add_executable(bench_fast bench_fast.cpp)
target_link_libraries(bench_fast PRIVATE ssfsrvm_solver ssfsrvm_warnings)
target_compile_definitions(bench_fast PRIVATE SSFSRVM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# One viscous section step at 1e3..1e5 blobs, direct against fast station field.
add_executable(bench_station_step bench_station_step.cpp)
target_link_libraries(bench_station_step PRIVATE ssfsrvm_solver ssfsrvm_warnings)
target_include_directories(bench_station_step PRIVATE ${CMAKE_SOURCE_DIR}/tests)
