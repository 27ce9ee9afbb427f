# tests of the mission engine
add_executable(manobra_engine_tests
  engine_util.cpp
  realtime_test.cpp
  runtime_test.cpp
  schedule_test.cpp
  structure_test.cpp
)
target_link_libraries(manobra_engine_tests PRIVATE manobra_warnings manobra_mission GTest::gtest_main)
gtest_discover_tests(manobra_engine_tests DISCOVERY_TIMEOUT 60)
