# nmg_scenario: the scenario file (YAML) as plain structs, validated, and the
# wiring every process derives from it (who talks to whom).
add_library(nmg_scenario STATIC
  src/scenario.cpp
  src/yaml_field.cpp
  src/yaml_extends.cpp
  src/fault_loader.cpp
  src/scenario_loader.cpp
  src/scenario_checks.cpp
  src/wiring.cpp)
target_include_directories(nmg_scenario PUBLIC include)
target_link_libraries(nmg_scenario PUBLIC nmg_core yaml-cpp)
nmg_set_warnings(nmg_scenario)
