# nmg_recording: what a process writes into the run's folder, and where: the
# per-tick CSV time series, the event log, the closing records, the raw
# waveforms and the progress file. The cores (nmg_sim) never touch files.
add_library(nmg_recording STATIC
  src/closings_file.cpp
  src/csv_recorder.cpp
  src/waveform_recorder.cpp
  src/event_log.cpp
  src/output_files.cpp
  src/progress_file.cpp
  src/short_requests.cpp)
target_include_directories(nmg_recording PUBLIC include)
target_link_libraries(nmg_recording PUBLIC nmg_sim nmg_core PRIVATE nlohmann_json::nlohmann_json)
nmg_set_warnings(nmg_recording)
