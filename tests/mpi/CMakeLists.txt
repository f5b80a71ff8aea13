# Issue 11: stations and sweep variants over MPI ranks. The sweep's own test (index / merge) needs no
# MPI and always runs; the mpirun tests only in an MPI build (SSFSRVM_MPI=ON, the release preset).
# Every test is a cmake -P script around the real `ssfsrvm` program.
set(SSFSRVM_EXE $<TARGET_FILE:ssfsrvm>)
set(_case ${CMAKE_SOURCE_DIR}/assets/cases/default_roll_decay.toml)

add_test(NAME sweep_cli
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DCASE=${_case} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_cli
          -DLAUNCH= -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)
set_tests_properties(sweep_cli PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" LABELS sweep)
ssfsrvm_add_gtest(test_sweep SOURCES test_sweep.cpp LIBS ssfsrvm_solver LABELS sweep)

if(NOT SSFSRVM_MPI)
  return()
endif()
if(NOT MPIEXEC_EXECUTABLE)
  message(WARNING "tests/mpi: MPI found but no mpiexec/mpirun: the mpirun tests are not added")
  return()
endif()

# The launcher on this machine's loopback only, more ranks than cores allowed. Open MPI: TCP over
# lo for both its runtime (oob) and its messages (btl), no shared-memory transport, the ob1 layer (no
# UCX or fabric probing): works the same in a bare CI container. Root (CI containers) needs Open MPI's
# two consent variables, set in the tests' environment (harmless otherwise).
set(_launch ${MPIEXEC_EXECUTABLE} ${MPIEXEC_PREFLAGS})
execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE _mpiexec_version ERROR_VARIABLE _mpiexec_version
                TIMEOUT 20)
if(_mpiexec_version MATCHES "Open MPI|OpenRTE")
  list(APPEND _launch --oversubscribe --bind-to none --mca pml ob1 --mca btl self,tcp --mca btl_tcp_if_include lo
       --mca oob_tcp_if_include lo)
else()
  message(STATUS "tests/mpi: ${MPIEXEC_EXECUTABLE} is not Open MPI's; the tests use it without loopback flags")
endif()
list(APPEND _launch ${MPIEXEC_NUMPROC_FLAG})
string(REPLACE ";" "|" _launch "${_launch}")  # through -D as one argument; the scripts split it again
set(_env "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The same case by 1 process and by 2 and 3 ranks: traces.csv byte for byte, the vorticity files
# (each written by its plane's owner) the same set with the same bytes, one summary.
set(_flow numerics.station_model=flow stations.count=6 numerics.t_end=0.3 numerics.body_panels=60
    output.vorticity_stations=[0.2,0.6] output.vorticity_times=[0.1,0.3])
string(REPLACE ";" "|" _flow "${_flow}")
add_test(NAME mpi_traces_zero_speed
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DCASE=${_case} -DSETS=${_flow} -DLAUNCH=${_launch} -DNPS=2|3
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/traces_zero_speed -P ${CMAKE_CURRENT_SOURCE_DIR}/traces.cmake)
# Forward speed: 1.2 m run at 3 m/s past a 3 m hull with planes 0.375 m apart, so planes are born at the
# bow and retired behind the stern during the run (the script checks that the plane at a given chi/L
# changed) while their ownership stays id % ranks.
set(_speed motion.speed=3.0 numerics.station_model=flow stations.count=8 numerics.dt=0.04 numerics.t_end=0.4
    numerics.body_panels=40 output.vorticity_stations=[0.3,0.7] output.vorticity_times=[0.2,0.4])
string(REPLACE ";" "|" _speed "${_speed}")
add_test(NAME mpi_traces_forward_speed
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DCASE=${_case} -DSETS=${_speed} -DLAUNCH=${_launch} -DNPS=2|3
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/traces_forward_speed -DMOVING=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/traces.cmake)
# SIGTERM to mpirun: every rank stops after the same step, and rank 0's summary and trace agree.
add_test(NAME mpi_stop
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DCASE=${_case} -DLAUNCH=${_launch}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/stop -P ${CMAKE_CURRENT_SOURCE_DIR}/stop.cmake)
# The sweep spread over 2 ranks gives the table of 1 process (but for the wall-time column).
add_test(NAME mpi_sweep
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DCASE=${_case} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi
          -DLAUNCH=${_launch} -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)
# The share alone, 3 ranks (gtest on every rank, rank 0 reports; any rank's failure fails the run).
add_executable(test_mpi_share test_mpi_share.cpp)
target_link_libraries(test_mpi_share PRIVATE ssfsrvm_parallel GTest::gtest ssfsrvm_warnings)
string(REPLACE "|" ";" _launch_list "${_launch}")
add_test(NAME mpi_share COMMAND ${_launch_list} 3 $<TARGET_FILE:test_mpi_share>)
set_tests_properties(mpi_traces_zero_speed mpi_traces_forward_speed mpi_sweep mpi_share mpi_stop PROPERTIES ENVIRONMENT "${_env}"
                     LABELS mpi PROCESSORS 2 TIMEOUT 300)
