# Tests of nmg_control (the paper's control laws) and of its in-process
# reference mode. Suites are named Control* so that `ctest -R Control` runs them.
nmg_add_test(control_blocks_test
  SOURCES discretization_test.cpp sync_and_latch_test.cpp topology_participation_test.cpp
          neighbour_angle_test.cpp overcurrent_test.cpp tie_voltage_matching_test.cpp
          consensus_attack_test.cpp consensus_plausibility_test.cpp
  LIBS nmg_control
  LABELS unit)

nmg_add_test(control_reference_test
  SOURCES test_networks.cpp droop_steady_state_test.cpp dapi_network_test.cpp
          phase_consensus_test.cpp restoration_sequence_test.cpp
  LIBS nmg_control_reference
  LABELS unit)
