# nmg_feeder_bench: EMT step cost of the 7-microgrid IEEE 123 network (stub sources) as a ratio
# to one bare klu_solve of the same matrix, and the cost of a breaker event.
add_executable(nmg_feeder_bench feeder_bench.cpp)
target_link_libraries(nmg_feeder_bench PRIVATE nmg_feeder nmg_scenario nmg_emt nmg_bench_common)
target_compile_definitions(nmg_feeder_bench PRIVATE NMG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nmg_set_warnings(nmg_feeder_bench)
