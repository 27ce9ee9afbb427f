# manobra::benchmark — `manobra bench SPEC`: planner benchmarks with OMPL's ompl::tools::Benchmark,
# one child process per run; OMPL's log, the Planner Arena database, a report (cairo).
# Stands on planning's public API and its exported OMPL seam (manobra::planning_ompl); OMPL,
# SQLite and cairo stay inside src/, the headers speak plain types.
find_package(SQLite3 REQUIRED)
add_library(manobra_benchmark
  src/spec.cpp
  src/prepare.cpp
  src/child.cpp
  src/runner.cpp
  src/log.cpp
  src/db.cpp
  src/merge.cpp
  src/plot.cpp
  src/report.cpp
)
add_library(manobra::benchmark ALIAS manobra_benchmark)
set_target_properties(manobra_benchmark PROPERTIES EXPORT_NAME benchmark)
target_include_directories(manobra_benchmark PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(manobra_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(manobra_benchmark
  PUBLIC manobra_planning manobra_support tl::expected
  PRIVATE manobra_warnings manobra_planning_ompl fmt::fmt nlohmann_json::nlohmann_json manobra_support_json
          SQLite::SQLite3 PkgConfig::CAIRO ${CMAKE_DL_LIBS})
# Bind every symbol when the program starts (the parent), not on a child's first call: each
# run's child would otherwise resolve OMPL's planner functions lazily inside the timed solve.
target_link_options(manobra_benchmark INTERFACE -Wl,-z,now)

# Tools over the library: solve_profile runs a spec's problems in one process (for profilers);
# checkers_table prints the field / FCL-only table of missions/bench/checkers.yaml from a
# `manobra bench --db` database.
if(MANOBRA_BUILD_BENCH)
  add_executable(solve_profile tools/solve_profile.cpp)
  target_include_directories(solve_profile PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(solve_profile PRIVATE manobra_warnings manobra_benchmark
                                              manobra_planning_ompl)
  add_executable(checkers_table tools/checkers_table.cpp)
  target_link_libraries(checkers_table PRIVATE manobra_warnings SQLite::SQLite3)
endif()
# OMPL's setup and benchmark headers (Boost within) are most of each source's compile time.
target_precompile_headers(manobra_benchmark PRIVATE <ompl/geometric/SimpleSetup.h>
                          <ompl/tools/benchmark/Benchmark.h> <nlohmann/json.hpp> <fmt/format.h>
                          <Eigen/Core>)
