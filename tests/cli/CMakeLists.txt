# tests for cli
# check, graph, list-actions, list-transitions: run the built manobra binary.
add_executable(manobra_cli_tests check_test.cpp feasibility_cli_test.cpp graph_test.cpp list_test.cpp
  notice_test.cpp prepare_test.cpp run_speed_test.cpp shipped_missions_test.cpp)
target_link_libraries(manobra_cli_tests PRIVATE manobra_warnings GTest::gtest_main
                                             nlohmann_json::nlohmann_json)
target_compile_definitions(manobra_cli_tests PRIVATE
  MANOBRA_BIN="$<TARGET_FILE:manobra>"
  MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
add_dependencies(manobra_cli_tests manobra)
gtest_discover_tests(manobra_cli_tests)
target_link_libraries(manobra_cli_tests PRIVATE manobra_test_common)
