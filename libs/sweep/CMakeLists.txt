# nmg_sweep: a study over many runs (`nmg sweep`, docs/sweeps.md). The sweep
# file, its expansion into runs and each run's scenario, the run records and
# sweep.csv, the plots' data and script, the Slurm job array's files: pure logic
# apart from sweep_folder.cpp (reads and writes DIR) and sweep_plots_draw.cpp
# (starts gnuplot). Starting and supervising the runs is the launcher's.
add_library(nmg_sweep STATIC
  src/field_catalog.cpp
  src/sweep_values.cpp
  src/sweep_spec.cpp
  src/sweep_runs.cpp
  src/run_scenario.cpp
  src/run_status.cpp
  src/sweep_table.cpp
  src/sweep_plots.cpp
  src/slurm_files.cpp
  src/sweep_folder.cpp
  src/sweep_plots_draw.cpp)
target_include_directories(nmg_sweep PUBLIC include)
target_link_libraries(nmg_sweep PUBLIC nmg_scenario nmg_core nlohmann_json::nlohmann_json
  PRIVATE nmg_models nmg_results yaml-cpp)
nmg_set_warnings(nmg_sweep)
