# nmg_models: the models a scenario names behind the plant, agent and relay
# cores (stand-in, EMT plant, the paper's agents and relays), the parsing of
# their scenario sections, and the in-process runner that drives the cores
# without DDS (reference and benchmark).
add_library(nmg_models STATIC
  src/model_factory.cpp
  src/model_registry.cpp
  src/model_checks.cpp
  src/emt_plant_params.cpp
  src/paper_params.cpp
  src/model_parameters.cpp
  src/parameter_docs.cpp
  src/paper_agent.cpp
  src/paper_relay.cpp
  src/in_process_run.cpp)
target_include_directories(nmg_models PUBLIC include)
target_link_libraries(nmg_models PUBLIC nmg_sim nmg_scenario nmg_control nmg_emt_plant PRIVATE nmg_recording)
nmg_set_warnings(nmg_models)
