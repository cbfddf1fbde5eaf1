# Validation of the feeder's EMT circuit against the phasor solver, the NMG layout checks and
# the export-network JSON round trip.
nmg_add_test(nmg_feeder_tests
  SOURCES
    describe_network_test.cpp
    fault_emt_vs_phasor_test.cpp
    feeder_test_support.cpp
    grid_connected_test.cpp
    islanded_nmg_test.cpp
    nmg_layout_test.cpp
    network_json_test.cpp
    network_json_phasor_test.cpp
  LIBS nmg_feeder nmg_emt_plant nmg_scenario nmg_powerflow nlohmann_json::nlohmann_json
  LABELS unit)
