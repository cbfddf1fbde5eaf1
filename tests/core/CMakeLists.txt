nmg_add_test(core_tests
  SOURCES link_model_test.cpp periodic_schedule_test.cpp peer_inbox_test.cpp tick_barrier_test.cpp
    fault_schedule_test.cpp replacement_slots_test.cpp coalescing_runner_test.cpp
    input_file_test.cpp stall_blame_test.cpp test_hooks_test.cpp exchange_stats_test.cpp
  LIBS nmg_core
  LABELS unit)
