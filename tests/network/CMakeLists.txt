nmg_add_test(nmg_network_tests
  SOURCES opendss_reader_test.cpp opendss_errors_test.cpp ieee_feeders_model_test.cpp regulators_test.cpp
  LIBS nmg_network
  LABELS unit)
