# Validation of the grid-forming inverter model against independent answers.
nmg_add_test(nmg_inverter_tests
  SOURCES
    bridge_branch_damping_test.cpp
    bridge_volt_seconds_test.cpp
    closed_loop_test.cpp
    lcl_phasor_test.cpp
    notch_filter_test.cpp
    pcc_measurement_test.cpp
    steady_state_init_test.cpp
    switching_vs_averaged_test.cpp
    unbalance_reference_test.cpp
  LIBS nmg_inverter
  LABELS unit)
