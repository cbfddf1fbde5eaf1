# End-to-end tests of the launcher and the lockstep protocol: real processes
# over Fast DDS, each run on its own DDS domain (two ctest jobs never collide).
nmg_add_test(integration_tests
  SOURCES nmg_process.cpp lockstep_run_test.cpp failure_test.cpp bad_input_test.cpp bad_input_corpus_test.cpp
          paper_run_test.cpp fault_run_test.cpp closing_record_run_test.cpp
  LIBS nmg_launcher nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 240)
add_dependencies(integration_tests nmg)
