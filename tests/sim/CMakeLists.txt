# The transport-free cores: the plant's membership, fault schedule and policies.
nmg_add_test(sim_tests
  SOURCES plant_core_test.cpp peer_inbox_set_test.cpp closing_record_test.cpp standin_closing_test.cpp
    agent_core_redo_test.cpp
  LIBS nmg_sim nmg_recording nmg_scenario
  LABELS unit)

# Replaces the global operator new to count allocations: alone in its executable.
nmg_add_test(sim_allocation_tests
  SOURCES save_allocation_test.cpp
  LIBS nmg_sim nmg_scenario
  LABELS unit)
