# Google Benchmark programs: never run as tests; their figures go in the docs. (Planner
# benchmarks are `manobra bench`, in benchmark/.)
add_subdirectory(mission)
add_subdirectory(world)
