# tests of manobra serve: the API over loopback (an ephemeral port), its refusals, the event
# streams and the faults of runs (batch's test plugin makes some crash), against a real
# `manobra serve` process.
find_package(SQLite3 REQUIRED)  # the store test makes a store of an earlier schema
add_executable(manobra_service_tests
  api_test.cpp
  events_test.cpp
  faults_test.cpp
  live_test.cpp
  load_test.cpp
  metrics_test.cpp
  page_test.cpp
  paths_test.cpp
  pause_test.cpp
  progress_test.cpp
  scenario_test.cpp
  speed_test.cpp
  store_test.cpp
)
target_include_directories(manobra_service_tests PRIVATE ${PROJECT_SOURCE_DIR}/service/src)
target_link_libraries(manobra_service_tests PRIVATE manobra_warnings manobra_service manobra_world manobra_test_common
                                                    GTest::gtest_main nlohmann_json::nlohmann_json
                                                    SQLite::SQLite3)
add_dependencies(manobra_service_tests manobra manobra_batch_trouble_plugin)
target_compile_definitions(manobra_service_tests PRIVATE
  MANOBRA_EXE="$<TARGET_FILE:manobra>"
  TROUBLE_PLUGIN="$<TARGET_FILE:manobra_batch_trouble_plugin>"
  MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
gtest_discover_tests(manobra_service_tests TEST_PREFIX "service." DISCOVERY_TIMEOUT 60)
