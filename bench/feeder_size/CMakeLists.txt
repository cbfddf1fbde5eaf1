# nmg_feeder_size_bench: EMT step cost against network size (IEEE 13, 34, 37, 123, grid-connected
# as their OpenDSS files give them), each as a ratio to one bare klu_solve of the same matrix,
# in one table. A plain main: rounds alternate between the cases.
add_executable(nmg_feeder_size_bench feeder_size_bench.cpp)
target_link_libraries(nmg_feeder_size_bench PRIVATE nmg_feeder nmg_emt nmg_bench_common)
target_compile_definitions(nmg_feeder_size_bench PRIVATE NMG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nmg_set_warnings(nmg_feeder_size_bench)
