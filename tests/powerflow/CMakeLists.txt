nmg_add_test(nmg_powerflow_tests
  SOURCES analytic_cases_test.cpp ieee123_published_test.cpp voltage_csv_test.cpp
          short_circuit_analytic_test.cpp short_circuit_ieee123_test.cpp fault_csv_test.cpp
          published_profile.cpp ieee13_published_test.cpp ieee37_published_test.cpp load_models_test.cpp
          ieee34_test.cpp
  LIBS nmg_powerflow
  LABELS unit)
