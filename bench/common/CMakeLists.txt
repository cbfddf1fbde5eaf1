# nmg_bench_common: what the benchmark executables share (the times kept for ratios, the KLU cases).
add_library(nmg_bench_common INTERFACE)
target_include_directories(nmg_bench_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nmg_bench_common INTERFACE benchmark::benchmark)
