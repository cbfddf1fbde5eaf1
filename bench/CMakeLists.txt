# Benchmarks: Google Benchmark executables and bench commands that print ratios.
add_subdirectory(emt)
