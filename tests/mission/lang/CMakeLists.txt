# tests of the mission language
add_executable(manobra_mission_lang_tests
  analysis_test.cpp
  builder_test.cpp
  errors_test.cpp
  faults_test.cpp
  flat_vector_test.cpp
  golden_test.cpp
  graph_test.cpp
  lfile_test.cpp
  limits_test.cpp
  memory_test.cpp
  missions_test.cpp
  params_test.cpp
  reader_test.cpp
  registry_test.cpp
  value_test.cpp
)
target_link_libraries(manobra_mission_lang_tests PRIVATE manobra_warnings manobra_mission GTest::gtest_main
                                                 fmt::fmt manobra_test_common)
target_compile_definitions(manobra_mission_lang_tests PRIVATE
  MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}"
  MANOBRA_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(manobra_mission_lang_tests)
