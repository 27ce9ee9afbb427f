# tests of manobra batch: the library (spec, verdicts, reports, shards) and the command, which
# runs real `manobra run` children (a test plugin makes some of them crash, hang or run out of
# memory).
add_library(manobra_batch_trouble_plugin MODULE trouble_plugin.cpp)
target_link_libraries(manobra_batch_trouble_plugin PRIVATE manobra_warnings manobra_mission)

add_executable(manobra_batch_tests
  spec_test.cpp
  verdict_test.cpp
  report_test.cpp
  command_test.cpp
  shard_test.cpp
  runner_test.cpp
)
target_link_libraries(manobra_batch_tests PRIVATE manobra_warnings manobra_batch GTest::gtest_main
                                                  nlohmann_json::nlohmann_json)
add_dependencies(manobra_batch_tests manobra manobra_batch_trouble_plugin)
target_compile_definitions(manobra_batch_tests PRIVATE
  MANOBRA_EXE="$<TARGET_FILE:manobra>"
  TROUBLE_PLUGIN="$<TARGET_FILE:manobra_batch_trouble_plugin>"
  MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
gtest_discover_tests(manobra_batch_tests TEST_PREFIX "batch." DISCOVERY_TIMEOUT 60)

# A real single-node Slurm cluster on 127.0.0.1 (skipped, and says so, when it cannot start).
add_test(NAME batch.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:manobra>
          ${MANOBRA_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_work)
set_tests_properties(batch.slurm PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${MANOBRA_TEST_CACHE}"
  SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
# Under CI=true a cluster that cannot start is a failure, never a skip: here without Slurm's
# tools on PATH, the script must exit 1 (and 77 without CI).
add_test(NAME batch.slurm_missing_is_a_failure_in_ci
  COMMAND env CI=true PATH=/nonexistent /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh
          $<TARGET_FILE:manobra> ${MANOBRA_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_ci_work)
set_tests_properties(batch.slurm_missing_is_a_failure_in_ci PROPERTIES
  PASS_REGULAR_EXPRESSION "FAILED \\(CI=true")
add_test(NAME batch.slurm_missing_is_a_skip_outside_ci
  COMMAND env -u CI PATH=/nonexistent /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh
          $<TARGET_FILE:manobra> ${MANOBRA_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_ci_work)
set_tests_properties(batch.slurm_missing_is_a_skip_outside_ci PROPERTIES
  PASS_REGULAR_EXPRESSION "^SKIPPED: munged is not installed")
target_link_libraries(manobra_batch_tests PRIVATE manobra_test_common manobra_support)
