# world benchmarks
add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE manobra_warnings manobra_world benchmark::benchmark fmt::fmt)
target_compile_definitions(world_bench PRIVATE MANOBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
