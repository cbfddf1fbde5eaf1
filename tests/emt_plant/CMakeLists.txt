# The EMT plant model against the phasor solver: islanded microgrids, breaker handling, all
# seven microgrids energized; config and error handling.
nmg_add_test(nmg_emt_plant_tests
  SOURCES
    allocation_counter.cpp
    breaker_test.cpp
    config_test.cpp
    islanded_microgrid_test.cpp
    no_allocation_test.cpp
    plant_test_support.cpp
    waveform_test.cpp
  LIBS nmg_emt_plant nmg_powerflow
  LABELS unit
  TIMEOUT 300)
