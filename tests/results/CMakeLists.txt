# The results stage: CSV reading, the physical metrics, the merged time
# series, the Fig. 6 script and the COMTRADE export, on synthetic run folders.
nmg_add_test(results_tests
  SOURCES synthetic_run.cpp csv_table_test.cpp first_times_test.cpp window_metrics_test.cpp
          stability_test.cpp metrics_json_test.cpp merged_timeseries_test.cpp fig6_script_test.cpp fig6_data_test.cpp
          comtrade_test.cpp program_runner_test.cpp run_results_test.cpp event_order_test.cpp
          closings_test.cpp
  LIBS nmg_results
  LABELS unit)
