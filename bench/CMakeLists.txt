# Benchmarks: Google Benchmark executables; `nmg bench-lockstep` is the protocol one.
add_subdirectory(common)
add_subdirectory(emt)
add_subdirectory(inverter)
add_subdirectory(feeder)
add_subdirectory(feeder_size)
add_subdirectory(emt_plant)
