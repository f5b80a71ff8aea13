find_package(benchmark REQUIRED CONFIG)
add_executable(bench_geometry bench_geometry.cpp)
target_link_libraries(bench_geometry PRIVATE ssfsrvm_solver benchmark::benchmark ssfsrvm_warnings)
target_compile_definitions(bench_geometry PRIVATE SSFSRVM_DATA_DIR_DEFAULT="${SSFSRVM_SHARED_DATA}")
