# tests of manobra bench: spec errors, real OMPL Benchmark runs in child processes over the
# shipped maze, crash isolation with a plugin of failing planners, the database against
# ompl_benchmark_statistics, the report and the command.
find_package(SQLite3 REQUIRED)
add_library(manobra_benchmark_trouble_planners MODULE trouble_planners.cpp)
target_include_directories(manobra_benchmark_trouble_planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(manobra_benchmark_trouble_planners PRIVATE manobra_warnings ${OMPL_LIBRARIES})
add_library(manobra_benchmark_probe_planner MODULE probe_planner.cpp)
target_include_directories(manobra_benchmark_probe_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_include_directories(manobra_benchmark_probe_planner PRIVATE ${MANOBRA_SOURCE_DIR}/tests/common)
target_link_libraries(manobra_benchmark_probe_planner PRIVATE manobra_warnings ${OMPL_LIBRARIES})

add_executable(manobra_benchmark_tests
  spec_test.cpp
  run_test.cpp
  crash_test.cpp
  output_test.cpp
  shard_test.cpp
)
target_link_libraries(manobra_benchmark_tests PRIVATE manobra_warnings manobra_benchmark GTest::gmock
                                                  GTest::gtest_main SQLite::SQLite3)
add_dependencies(manobra_benchmark_tests manobra manobra_benchmark_trouble_planners
                 manobra_benchmark_probe_planner)
target_compile_definitions(manobra_benchmark_tests PRIVATE
  MANOBRA_EXE="$<TARGET_FILE:manobra>"
  TROUBLE_PLANNERS="$<TARGET_FILE:manobra_benchmark_trouble_planners>"
  PROBE_PLANNER="$<TARGET_FILE:manobra_benchmark_probe_planner>"
  MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
gtest_discover_tests(manobra_benchmark_tests TEST_PREFIX "benchmark." DISCOVERY_TIMEOUT 60)
target_link_libraries(manobra_benchmark_tests PRIVATE manobra_test_common)

# The bench's shards as a Slurm job array and the dependent merge, on a real single-node cluster
# (skipped, and says so, when it cannot start; see tests/common/slurm_cluster.sh).
add_test(NAME benchmark.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:manobra>
          ${MANOBRA_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_work)
set_tests_properties(benchmark.slurm PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${MANOBRA_TEST_CACHE}"
  SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
