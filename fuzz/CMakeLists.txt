# libFuzzer targets (docs/fuzzing.md): the scenario parser with the model checks, and the
# OpenDSS reader. Only with NMG_BUILD_FUZZERS (the "fuzz" preset), which instruments every
# library; scripts/run_fuzzers.sh builds and runs them.
function(nmg_add_fuzzer name source)
  add_executable(${name} ${source})
  nmg_set_warnings(${name})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE NMG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

nmg_add_fuzzer(fuzz_scenario scenario_fuzzer.cpp nmg_models nmg_scenario)
nmg_add_fuzzer(fuzz_opendss opendss_fuzzer.cpp nmg_network)
add_custom_target(fuzzers DEPENDS fuzz_scenario fuzz_opendss)
