# The scenario's models: the shipped paper scenario against the feeder, the
# paper agent and relay adapters against the control library's rules, and the
# model sections' error messages.
nmg_add_test(nmg_models_tests
  SOURCES paper_scenario_test.cpp paper_relay_test.cpp paper_agent_test.cpp parameter_docs_test.cpp model_contract_test.cpp
  LIBS nmg_models nmg_emt_plant nmg_network nmg_feeder
  LABELS unit)
