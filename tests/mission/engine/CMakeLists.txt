# tests of the mission engine
add_executable(manobra_mission_engine_tests
  engine_util.cpp
  missions_test.cpp
  outcomes_test.cpp
  pause_test.cpp
  plugin_test.cpp
  realtime_test.cpp
  run_command_test.cpp
  runtime_test.cpp
  schedule_test.cpp
  signal_test.cpp
  structure_test.cpp
  stuck_test.cpp
  timeline_test.cpp
  workers_test.cpp
)
target_link_libraries(manobra_mission_engine_tests PRIVATE manobra_warnings manobra_mission GTest::gtest_main
  manobra_test_common)

# The example plugin (examples/plugin, its own CMake project) and plugins that fail on purpose.
add_subdirectory(${MANOBRA_SOURCE_DIR}/examples/plugin ${CMAKE_CURRENT_BINARY_DIR}/example_plugin)
add_dependencies(manobra_mission_engine_tests manobra_example_plugin)
target_compile_definitions(manobra_mission_engine_tests PRIVATE
  EXAMPLE_PLUGIN="$<TARGET_FILE:manobra_example_plugin>")
foreach(kind 1 2 3 4)
  add_library(manobra_bad_plugin_${kind} MODULE bad_plugin.cpp)
  target_compile_definitions(manobra_bad_plugin_${kind} PRIVATE BAD_KIND=${kind})
  target_link_libraries(manobra_bad_plugin_${kind} PRIVATE manobra_mission)
  add_dependencies(manobra_mission_engine_tests manobra_bad_plugin_${kind})
  target_compile_definitions(manobra_mission_engine_tests PRIVATE
    BAD_PLUGIN_${kind}="$<TARGET_FILE:manobra_bad_plugin_${kind}>")
endforeach()

target_compile_definitions(manobra_mission_engine_tests PRIVATE MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")

# An action whose step never returns, for `manobra run` runs as child processes.
add_library(manobra_stuck_plugin MODULE stuck_plugin.cpp)
target_link_libraries(manobra_stuck_plugin PRIVATE manobra_mission)
add_dependencies(manobra_mission_engine_tests manobra_stuck_plugin)
target_compile_definitions(manobra_mission_engine_tests PRIVATE
  STUCK_PLUGIN="$<TARGET_FILE:manobra_stuck_plugin>")

# `manobra run` itself.
add_dependencies(manobra_mission_engine_tests manobra)
target_compile_definitions(manobra_mission_engine_tests PRIVATE MANOBRA_EXE="$<TARGET_FILE:manobra>")

gtest_discover_tests(manobra_mission_engine_tests DISCOVERY_TIMEOUT 60)

# find_package(manobra) from a project outside the tree, against a fresh install.
add_test(NAME mission.engine.find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${MANOBRA_SOURCE_DIR}
          -DCXX=${CMAKE_CXX_COMPILER} "-DSANITIZE=${MANOBRA_SANITIZE}"
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/export_work -P
          ${CMAKE_CURRENT_SOURCE_DIR}/export/export_test.cmake)
set_tests_properties(mission.engine.find_package PROPERTIES TIMEOUT 300)

# ThreadSanitizer builds (scripts/test.sh, stage tsan): the engine's concurrent parts (worker pool,
# real-time clock, guarded calls, stop requests) without `manobra run` and its plugins, so that
# the stage needs the mission library only. Its tests are named threads.<suite>.<test>.
if(MANOBRA_SANITIZE MATCHES "thread")
  add_executable(manobra_mission_engine_thread_tests engine_util.cpp missions_test.cpp realtime_test.cpp
    runtime_test.cpp schedule_test.cpp structure_test.cpp stuck_test.cpp timeline_test.cpp
    workers_test.cpp)
  target_link_libraries(manobra_mission_engine_thread_tests PRIVATE manobra_warnings manobra_mission
                                                            manobra_test_common GTest::gtest_main)
  target_compile_definitions(manobra_mission_engine_thread_tests PRIVATE
    MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
  gtest_discover_tests(manobra_mission_engine_thread_tests TEST_PREFIX "threads." DISCOVERY_TIMEOUT 60)
endif()
