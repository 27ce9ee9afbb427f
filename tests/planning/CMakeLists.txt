# tests for planning
add_executable(manobra_planning_tests
  geometry_test.cpp
  follower_test.cpp
  plan_test.cpp
  planners_test.cpp)
if(TARGET manobra_world)
  target_sources(manobra_planning_tests PRIVATE world_space_test.cpp actions_test.cpp binding_test.cpp
    waypoints_test.cpp shipped_missions_test.cpp ground_test.cpp)
  target_sources(manobra_planning_tests PRIVATE picture_test.cpp scenario_test.cpp
    maps_actions_test.cpp realtime_test.cpp tunnel_clearance_test.cpp)
  target_sources(manobra_planning_tests PRIVATE faults_test.cpp bounds_test.cpp feasibility_test.cpp)
  # budget_test.cpp: the actions' budget rules (planning/src/actions/legs.h), beside their runs
  # corridor_test.cpp: tubes barely wider than the vehicle, open to both checkers
  target_sources(manobra_planning_tests PRIVATE budget_test.cpp corridor_test.cpp)
  # png_test.cpp: the picture's PNG writer (planning/src/picture/png.cpp) against cairo's own
  target_sources(manobra_planning_tests PRIVATE png_test.cpp)
  target_link_libraries(manobra_planning_tests PRIVATE PkgConfig::CAIRO)
  target_include_directories(manobra_planning_tests PRIVATE ${MANOBRA_SOURCE_DIR}/planning/src)
endif()
target_link_libraries(manobra_planning_tests PRIVATE manobra_planning manobra_warnings GTest::gtest_main
  manobra_test_common)
target_compile_definitions(manobra_planning_tests PRIVATE MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
gtest_discover_tests(manobra_planning_tests DISCOVERY_TIMEOUT 60)
# the curve space's own Dubins words (planning/src/detail): needs OMPL's headers
add_executable(manobra_planning_dubins_tests dubins_test.cpp dubins_lengths_test.cpp)
target_include_directories(manobra_planning_dubins_tests PRIVATE ${MANOBRA_SOURCE_DIR}/planning/src)
target_link_libraries(manobra_planning_dubins_tests PRIVATE manobra_planning_ompl)
target_include_directories(manobra_planning_dubins_tests SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(manobra_planning_dubins_tests PRIVATE manobra_planning manobra_warnings
  ${OMPL_LIBRARIES} GTest::gtest_main)
gtest_discover_tests(manobra_planning_dubins_tests DISCOVERY_TIMEOUT 60)
# `manobra run` with --picture and --scenario: runs the built binary
if(TARGET manobra_world AND TARGET manobra)
  add_executable(manobra_planning_cli_tests run_cli_test.cpp)
  target_link_libraries(manobra_planning_cli_tests PRIVATE manobra_warnings manobra_world
    GTest::gtest_main)
  target_compile_definitions(manobra_planning_cli_tests PRIVATE MANOBRA_BIN="$<TARGET_FILE:manobra>"
    MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
  add_dependencies(manobra_planning_cli_tests manobra)
  target_link_libraries(manobra_planning_cli_tests PRIVATE manobra_test_common)
  gtest_discover_tests(manobra_planning_cli_tests DISCOVERY_TIMEOUT 60)
endif()
