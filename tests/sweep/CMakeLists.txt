nmg_add_test(sweep_tests
  SOURCES sweep_test_files.cpp field_catalog_test.cpp sweep_spec_test.cpp run_scenario_test.cpp run_status_test.cpp
          sweep_table_test.cpp sweep_plots_test.cpp slurm_files_test.cpp
  LIBS nmg_sweep nmg_scenario nlohmann_json::nlohmann_json
  LABELS unit)
