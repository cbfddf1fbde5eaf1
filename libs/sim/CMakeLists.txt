# nmg_sim: the transport-free cores of the plant, agent and relay processes,
# the interfaces of the models behind them and the stand-in models; no I/O.
# What the processes write is nmg_recording; the scenario's real models and
# the in-process runner are in nmg_models.
add_library(nmg_sim STATIC
  src/agent_core.cpp
  src/relay_core.cpp
  src/plant_core.cpp
  src/closing_record.cpp
  src/short_measurement.cpp
  src/command_plausibility.cpp
  src/standin.cpp)
target_include_directories(nmg_sim PUBLIC include)
target_link_libraries(nmg_sim PUBLIC nmg_scenario nmg_core)
nmg_set_warnings(nmg_sim)
