# nmg_results: what a power engineer reads after a run, computed from the run
# folder's time series: the CSV reader, the physical metrics of summary.json,
# the merged timeseries.csv, the Fig. 6 plot (a gnuplot script) and the
# COMTRADE export (docs/outputs.md). Pure logic apart from run_folder.cpp,
# program_runner.cpp and run_results.cpp, which touch files and processes.
add_library(nmg_results STATIC
  src/table.cpp
  src/csv_lines.cpp
  src/csv_table.cpp
  src/channels.cpp
  src/row_window.cpp
  src/first_times.cpp
  src/deviation_metrics.cpp
  src/share_metrics.cpp
  src/stability.cpp
  src/metrics.cpp
  src/metrics_json.cpp
  src/merged_timeseries.cpp
  src/fig6_data.cpp
  src/fig6_script.cpp
  src/comtrade_record.cpp
  src/comtrade_writer.cpp
  src/report_text.cpp
  src/number_text.cpp
  src/scenario_ids.cpp
  src/run_folder.cpp
  src/program_runner.cpp
  src/run_results.cpp
  src/event_order.cpp
  src/closings.cpp)
target_include_directories(nmg_results PUBLIC include)
target_link_libraries(nmg_results PUBLIC nmg_scenario nmg_core nlohmann_json::nlohmann_json PRIVATE nmg_sim nmg_recording)
nmg_set_warnings(nmg_results)
