# tests of manobra::support: located errors and readers, files, text helpers, processes.
add_executable(manobra_support_tests
  located_test.cpp
  tree_test.cpp
  reader_test.cpp
  files_test.cpp
  text_test.cpp
  process_test.cpp
)
target_link_libraries(manobra_support_tests PRIVATE manobra_warnings manobra_support
                                                    manobra_test_common manobra_support_json
                                                    GTest::gtest_main)
gtest_discover_tests(manobra_support_tests TEST_PREFIX "support." DISCOVERY_TIMEOUT 60)
