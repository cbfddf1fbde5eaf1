# nmg_inverter_bench: EMT step cost of one inverter (averaged, switching) as a ratio to
# the bare step of the same small circuit.
add_executable(nmg_inverter_bench inverter_bench.cpp)
target_link_libraries(nmg_inverter_bench PRIVATE nmg_inverter nmg_bench_common)
nmg_set_warnings(nmg_inverter_bench)
