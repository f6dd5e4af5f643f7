# Fuzzing of the configuration loaders (fuzz_config.cpp).
# - TILTSIM_FUZZ=ON (clang++ only): tiltsim_fuzz_config, the libFuzzer executable; run it with
#   scripts/dev/fuzz.sh SECONDS.
# - With the tests: tiltsim_fuzz_replay feeds every input of the corpora to the same harness once
#   (CTest fuzz_corpus_replay), so inputs that once crashed stay fixed in every build.
set(TILTSIM_FUZZ_CORPORA
  ${PROJECT_SOURCE_DIR}/fuzz/corpus
  ${PROJECT_SOURCE_DIR}/configs
  ${PROJECT_SOURCE_DIR}/scenarios
  ${PROJECT_SOURCE_DIR}/tests/bad_inputs)

if(TILTSIM_FUZZ)
  add_executable(tiltsim_fuzz_config fuzz_config.cpp)
  target_link_libraries(tiltsim_fuzz_config PRIVATE tiltsim_core tiltsim_options)
  target_compile_definitions(tiltsim_fuzz_config PRIVATE TILTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(tiltsim_fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

if(TILTSIM_BUILD_TESTS AND NOT TILTSIM_FUZZ)
  add_executable(tiltsim_fuzz_replay fuzz_config.cpp replay_main.cpp)
  target_link_libraries(tiltsim_fuzz_replay PRIVATE tiltsim_core tiltsim_options)
  target_compile_definitions(tiltsim_fuzz_replay PRIVATE TILTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME fuzz_corpus_replay COMMAND tiltsim_fuzz_replay ${TILTSIM_FUZZ_CORPORA})
  set_tests_properties(fuzz_corpus_replay PROPERTIES TIMEOUT 300)
endif()
