# Strong scaling of the station parallelism over MPI ranks (issue 11): bench_mpi_stations, launched by
# strong_scaling.sh at 1 and 2 ranks. Only in an MPI build.
if(NOT TARGET ssfsrvm_parallel)
  return()
endif()
find_package(OpenMP REQUIRED)
add_executable(bench_mpi_stations bench_mpi_stations.cpp)
target_link_libraries(bench_mpi_stations PRIVATE ssfsrvm_parallel OpenMP::OpenMP_CXX ssfsrvm_warnings)
target_compile_definitions(bench_mpi_stations PRIVATE SSFSRVM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
