# Tests mirror the modules. Each module's directory adds its own executables.
set(MANOBRA_SOURCE_DIR ${PROJECT_SOURCE_DIR})
add_subdirectory(common)  # fixtures every test module shares
add_subdirectory(support)
add_subdirectory(mission)
add_subdirectory(world)
add_subdirectory(planning)
add_subdirectory(cli)
add_subdirectory(batch)
add_subdirectory(benchmark)
add_subdirectory(service)
add_subdirectory(web)  # the monitor in headless Chromium
add_subdirectory(docs)  # the marked examples of README.md and docs/ run as written
add_subdirectory(fuzz)  # replay of the fuzz corpora and regressions (tests/fuzz)

# GoogleTest precompiled once per test executable (nlohmann/json too where tests read JSON):
# parsing those headers is most of a test file's compile time.
foreach(t manobra_mission_lang_tests manobra_mission_engine_tests manobra_world_tests manobra_planning_tests
          manobra_planning_cli_tests manobra_benchmark_tests manobra_support_tests)
  if(TARGET ${t})
    target_precompile_headers(${t} PRIVATE <gtest/gtest.h>)
  endif()
endforeach()
foreach(t manobra_cli_tests manobra_batch_tests manobra_service_tests)
  if(TARGET ${t})
    target_precompile_headers(${t} PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
  endif()
endforeach()
