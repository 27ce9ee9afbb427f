# Fuzzing of every reader (docs/fuzzing.md). One source per target, fuzz_<target>.cpp, defining
# LLVMFuzzerTestOneInput.
# - With MANOBRA_BUILD_FUZZ (clang): fuzz_<target>, a libFuzzer executable (scripts/fuzz.sh runs
#   them all).
# - Otherwise: replay_<target>, the same source with replay_main.cpp, registered as the CTest test
#   fuzz_replay_<target>: it feeds every file of corpus/<target>/ and regressions/<target>/ to the
#   target, so a crash once found and fixed stays fixed.
set(MANOBRA_FUZZ_TARGETS mission value octomap vehicle batch bench scenario points)
set(fuzz_libs_mission manobra_mission manobra_planning)
set(fuzz_libs_value manobra_mission)
set(fuzz_libs_octomap manobra_world)
set(fuzz_libs_vehicle manobra_world)
set(fuzz_libs_batch manobra_batch)
set(fuzz_libs_bench manobra_benchmark)
set(fuzz_libs_scenario manobra_planning)
set(fuzz_libs_points manobra_planning nlohmann_json::nlohmann_json)

foreach(target IN LISTS MANOBRA_FUZZ_TARGETS)
  if(MANOBRA_BUILD_FUZZ)
    set(exe fuzz_${target})
    add_executable(${exe} fuzz_${target}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe replay_${target})
    add_executable(${exe} fuzz_${target}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${target}
             COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS fuzz TIMEOUT 60)
  endif()
  target_link_libraries(${exe} PRIVATE manobra_warnings ${fuzz_libs_${target}})
  target_compile_definitions(${exe} PRIVATE MANOBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(target STREQUAL "value")
    # the strict number texts under the VAR parser (mission/src/lang/numbers.h)
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/mission/src/lang)
  endif()
endforeach()
