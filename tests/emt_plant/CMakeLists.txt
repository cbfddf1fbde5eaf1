# The EMT plant model against the phasor solver: islanded microgrids, breaker handling, all
# seven microgrids energized; closing records; config and error handling.
nmg_add_test(nmg_emt_plant_tests
  SOURCES
    breaker_test.cpp
    closing_monitor_test.cpp
    closing_record_test.cpp
    config_test.cpp
    ieee34_islands_test.cpp
    islanded_microgrid_test.cpp
    plant_test_support.cpp
    short_circuit_test.cpp
    waveform_test.cpp
  LIBS nmg_emt_plant nmg_scenario nmg_powerflow
  LABELS unit
  TIMEOUT 300)

# Replaces the global operator new (allocation_counter.cpp), so it is an executable of its
# own: linked into the others it mismatches the sanitizers' allocators (the asan preset
# leaves out the NoAllocation tests).
nmg_add_test(nmg_emt_plant_no_allocation_tests
  SOURCES
    allocation_counter.cpp
    no_allocation_test.cpp
    plant_test_support.cpp
  LIBS nmg_emt_plant nmg_scenario nmg_powerflow
  LABELS unit)
