# manobra::bench — `manobra bench SPEC`: planner benchmarks with OMPL's ompl::tools::Benchmark,
# one child process per run; OMPL's log, the Planner Arena database, a report (cairo).
# OMPL, SQLite and cairo stay inside these sources; the headers (bench*.h) speak plain types.
find_package(yaml-cpp REQUIRED)
find_package(SQLite3 REQUIRED)
add_library(manobra_bench
  spec.cpp
  prepare.cpp
  child.cpp
  runner.cpp
  log.cpp
  db.cpp
  plot.cpp
  report.cpp
)
add_library(manobra::bench ALIAS manobra_bench)
target_include_directories(manobra_bench PUBLIC ${PROJECT_SOURCE_DIR}/planning/include)
# planning's OMPL detail headers, and batch's located-error spec reader
target_include_directories(manobra_bench PRIVATE ${PROJECT_SOURCE_DIR}/planning/src
                                                 ${PROJECT_SOURCE_DIR}/batch/src)
target_include_directories(manobra_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(manobra_bench
  PUBLIC manobra_planning manobra_batch tl::expected
  PRIVATE manobra_warnings ${OMPL_LIBRARIES} fmt::fmt nlohmann_json::nlohmann_json yaml-cpp
          SQLite::SQLite3 PkgConfig::CAIRO ${CMAKE_DL_LIBS})
# Bind every symbol when the program starts (the parent), not on a child's first call: each
# run's child would otherwise resolve OMPL's planner functions lazily inside the timed solve.
target_link_options(manobra_bench INTERFACE -Wl,-z,now)
