# Benchmarks (Google Benchmark): never run as tests; figures go in the README.
add_subdirectory(mission)
add_subdirectory(world)
add_subdirectory(planning)
