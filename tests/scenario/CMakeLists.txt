nmg_add_test(scenario_tests
  SOURCES scenario_loader_test.cpp layout_loader_test.cpp wiring_test.cpp yaml_extends_test.cpp fault_loader_test.cpp on_demand_short_test.cpp
  LIBS nmg_scenario yaml-cpp
  LABELS unit)
