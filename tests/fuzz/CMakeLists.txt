# Fuzz targets of the input paths (issue: no input may crash the program).
# In every build: replay drivers run the seed corpus and the kept crash inputs as regression tests.
# With -DSSFSRVM_FUZZ=ON and clang (the `fuzz` preset): libFuzzer binaries; scripts/fuzz.sh runs them.
foreach(target case_file mesh)
  add_executable(fuzz_replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE ssfsrvm_solver)
  add_test(NAME fuzz_corpus_${target}
    COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(SSFSRVM_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE ssfsrvm_solver)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
