# nmg_sim: the transport-free cores of the plant, agent and relay processes,
# the pluggable models behind them, recording, and the in-process runner that
# drives the same cores without DDS (reference and benchmark).
add_library(nmg_sim STATIC
  src/agent_core.cpp
  src/relay_core.cpp
  src/plant_core.cpp
  src/standin.cpp
  src/model_factory.cpp
  src/csv_recorder.cpp
  src/event_log.cpp
  src/output_files.cpp
  src/in_process_run.cpp
  src/progress_file.cpp)
target_include_directories(nmg_sim PUBLIC include)
target_link_libraries(nmg_sim PUBLIC nmg_scenario nmg_core PRIVATE nlohmann_json::nlohmann_json)
nmg_set_warnings(nmg_sim)
