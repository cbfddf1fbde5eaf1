# nmg_scenario: the scenario file (YAML) as plain structs, validated, and the
# wiring every process derives from it (who talks to whom).
add_library(nmg_scenario STATIC
  src/scenario.cpp
  src/yaml_field.cpp
  src/parameter_table.cpp
  src/scenario_parameters.cpp
  src/yaml_extends.cpp
  src/fault_loader.cpp
  src/on_demand_short.cpp
  src/layout_loader.cpp
  src/scenario_loader.cpp
  src/scenario_checks.cpp
  src/wiring.cpp)
target_include_directories(nmg_scenario PUBLIC include)
# yaml-cpp is private: the other libraries see scenarios as typed structs.
target_link_libraries(nmg_scenario PUBLIC nmg_core nmg_control nmg_layout PRIVATE yaml-cpp)
nmg_set_warnings(nmg_scenario)
