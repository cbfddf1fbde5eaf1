# End-to-end tests of the launcher and the lockstep protocol: real processes
# over Fast DDS, each run on its own DDS domain (two ctest jobs never collide).
nmg_add_test(integration_tests
  SOURCES nmg_process.cpp lockstep_run_test.cpp failure_test.cpp bad_input_test.cpp bad_input_corpus_test.cpp
          paper_run_test.cpp fault_run_test.cpp closing_record_run_test.cpp ieee34_run_test.cpp
          writer_owner_run_test.cpp short_fault_run_test.cpp coordination_run_test.cpp validate_plan_test.cpp sweep_run_test.cpp
          intruder_process.cpp security_run_test.cpp security_files_test.cpp file_argument_test.cpp
          stuck_process_test.cpp reopened_tick_test.cpp attack_run_test.cpp
  LIBS nmg_launcher nmg_results nlohmann_json::nlohmann_json yaml-cpp
  LABELS integration
  TIMEOUT 240)
add_dependencies(integration_tests nmg)

# Two runs beside a busy loop per core (starvation_test.cpp): alone, since the
# loops would slow the tests beside it; `ctest -LE starvation` leaves it out.
nmg_add_test(starvation_tests
  SOURCES nmg_process.cpp starvation_test.cpp
  LIBS nmg_launcher nlohmann_json::nlohmann_json
  LABELS starvation
  TIMEOUT 240
  SERIAL)
add_dependencies(starvation_tests nmg)

# Runs across test hosts (network namespaces, docs/deployment.md): root only,
# skipped elsewhere; a binary of its own so it builds and runs without the rest.
nmg_add_test(test_hosts_tests
  SOURCES nmg_process.cpp test_hosts_run_test.cpp
  LIBS nmg_launcher nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300)
add_dependencies(test_hosts_tests nmg)

# A stray writer on a run's domain, for WhoMayWrite (writer_owner_run_test.cpp).
add_executable(nmg_intruder intruder.cpp)
target_link_libraries(nmg_intruder PRIVATE nmg_dds nmg_idl fastrtps fastcdr)
nmg_set_warnings(nmg_intruder)
add_dependencies(integration_tests nmg_intruder)
target_compile_definitions(integration_tests PRIVATE NMG_INTRUDER="$<TARGET_FILE:nmg_intruder>")

# Runs across machines (docs/deployment.md) rehearsed on one: `nmg plan` and
# separate `nmg node` processes; a binary of its own, like the test hosts'.
nmg_add_test(node_tests
  SOURCES nmg_process.cpp node_run_test.cpp
  LIBS nmg_launcher nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300)
add_dependencies(node_tests nmg)
