# Parallel layer (issue 11). The sweep (solver/cases/sweep.cpp) needs no MPI and joins ssfsrvm_solver;
# the MPI pieces (the station share, the sweep's row channel, MPI start-up) are a separate small
# library, ssfsrvm_parallel, built only with SSFSRVM_MPI=ON, so ssfsrvm_solver itself never links MPI.
target_sources(ssfsrvm_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cases/sweep.cpp)

if(SSFSRVM_MPI)
  add_library(ssfsrvm_parallel STATIC mpi_share.cpp)
  target_link_libraries(ssfsrvm_parallel PUBLIC ssfsrvm_solver MPI::MPI_CXX PRIVATE ssfsrvm_warnings)
  # Code that may use the MPI pieces tests this definition (app/cli/placement.cpp, main.cpp).
  # The MPI C API only: the deprecated C++ bindings of mpi.h do not compile warning-free.
  target_compile_definitions(ssfsrvm_parallel PUBLIC SSFSRVM_WITH_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
