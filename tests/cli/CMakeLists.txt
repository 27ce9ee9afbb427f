# tests for cli
# check, graph, list-actions, list-transitions: run the built manobra binary.
add_executable(cli_lang_tests check_test.cpp graph_test.cpp list_test.cpp shipped_missions_test.cpp)
target_link_libraries(cli_lang_tests PRIVATE manobra_warnings GTest::gtest_main
                                             nlohmann_json::nlohmann_json)
target_compile_definitions(cli_lang_tests PRIVATE
  MANOBRA_BIN="$<TARGET_FILE:manobra>"
  MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
add_dependencies(cli_lang_tests manobra)
gtest_discover_tests(cli_lang_tests)
