# nmg_emt_bench: EMT step cost vs a bare klu_solve, and breaker-event refactor cost.
add_executable(nmg_emt_bench emt_bench.cpp synthetic_feeder.cpp)
target_link_libraries(nmg_emt_bench PRIVATE nmg_emt nmg::klu nmg_bench_common)
nmg_set_warnings(nmg_emt_bench)
