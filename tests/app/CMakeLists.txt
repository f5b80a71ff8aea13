# The command line as users run it: exit codes and messages for good and bad input.
set(SSFSRVM_EXE $<TARGET_FILE:ssfsrvm>)
add_test(NAME cli_bad_inputs
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DDATA=${SSFSRVM_SHARED_DATA} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_inputs.cmake)
add_test(NAME cli_commands
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DDATA=${SSFSRVM_SHARED_DATA} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_ok
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_commands.cmake)
set_tests_properties(cli_commands PROPERTIES ENVIRONMENT "DISPLAY=")
add_test(NAME run_cli
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
# Kill (SIGKILL) and resume: the traces come out byte for byte as an uninterrupted run's (seconds).
add_test(NAME run_resume_cli
  COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_resume
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_resume_cli.cmake)

# `ssfsrvm render-run` hands over to the workbench's headless mode: only where that is built.
if(TARGET ssfsrvm-workbench)
  add_test(NAME cli_render_run
    COMMAND ${CMAKE_COMMAND} -DEXE=${SSFSRVM_EXE} -DCASE=${CMAKE_SOURCE_DIR}/assets/cases/default_roll_decay.toml
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/render_run_work -P ${CMAKE_CURRENT_SOURCE_DIR}/render_run_cli.cmake)
  set_tests_properties(cli_render_run PROPERTIES ENVIRONMENT "DISPLAY=" LABELS gui)
endif()

# CLI tests kept by one area each, in its own file (one owner per file; absent files are skipped).
foreach(part ensemble ikeda bench mel viscous pmm waves run_png squat oscillating)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${part}_cli_tests.cmake OPTIONAL)
endforeach()
