# The 2-D section flow (solver/section). Fast checks by default; the long time-domain runs (frequency
# sweeps, the NTNU decay) in a second executable labelled validation.
ssfsrvm_add_gtest(test_solver_section
  SOURCES
    test_added_mass.cpp
    test_cauchy.cpp
    test_hydrostatics.cpp
    test_forced.cpp
    test_wavemaker.cpp
    test_depth_errors.cpp
    test_mel.cpp
    test_mel_body.cpp
    test_station_model.cpp
    test_flow_station.cpp
    test_section_flow.cpp
    test_fixed_block.cpp
    test_known_map.cpp
    test_reference_solve.cpp
  LIBS ssfsrvm_solver)
target_include_directories(test_solver_section PRIVATE ${CMAKE_SOURCE_DIR}/tests)

ssfsrvm_add_gtest(test_solver_section_validation
  SOURCES test_validation.cpp test_mel_body_validation.cpp
  LIBS ssfsrvm_solver
  LABELS validation)
target_include_directories(test_solver_section_validation PRIVATE ${CMAKE_SOURCE_DIR}/tests)

# The command line: `ssfsrvm section forced|decay` (tests/app/section_cli.cmake).
add_test(NAME cli_section
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ssfsrvm> -P ${CMAKE_SOURCE_DIR}/tests/app/section_cli.cmake)

# The random vortex method (tests/solver/section/vortex).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vortex/CMakeLists.txt)
  add_subdirectory(vortex)
endif()
