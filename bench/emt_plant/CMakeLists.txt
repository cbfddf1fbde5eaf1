# nmg_emt_plant_bench: wall time of 10 s simulated by the EMT plant alone at fixed references
# (averaged 20 us, switching 5 us) and the EMT step cost with 7 inverters as a ratio to one
# bare klu_solve of the same matrix. A plain main: each case is one long run, not a loop.
add_executable(nmg_emt_plant_bench emt_plant_bench.cpp)
target_link_libraries(nmg_emt_plant_bench PRIVATE nmg_emt_plant nmg_scenario nmg_bench_common)
target_compile_definitions(nmg_emt_plant_bench PRIVATE NMG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nmg_set_warnings(nmg_emt_plant_bench)
