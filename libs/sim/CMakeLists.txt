# nmg_sim: the transport-free cores of the plant, agent and relay processes,
# the interfaces of the models behind them, the stand-in models, and
# recording. The scenario's real models and the in-process runner are in
# nmg_models.
add_library(nmg_sim STATIC
  src/agent_core.cpp
  src/relay_core.cpp
  src/plant_core.cpp
  src/closing_record.cpp
  src/short_measurement.cpp
  src/command_plausibility.cpp
  src/closings_file.cpp
  src/standin.cpp
  src/csv_recorder.cpp
  src/waveform_recorder.cpp
  src/event_log.cpp
  src/output_files.cpp
  src/progress_file.cpp)
target_include_directories(nmg_sim PUBLIC include)
target_link_libraries(nmg_sim PUBLIC nmg_scenario nmg_core PRIVATE nlohmann_json::nlohmann_json)
nmg_set_warnings(nmg_sim)
