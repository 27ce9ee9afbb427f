# planning benchmarks: solve_profile runs a bench spec's problems in one process (for profilers)
if(TARGET manobra_bench)
  add_executable(solve_profile solve_profile.cpp)
  target_include_directories(solve_profile PRIVATE ${PROJECT_SOURCE_DIR}/planning/src
                                                   ${PROJECT_SOURCE_DIR}/planning/src/bench
                                                   ${PROJECT_SOURCE_DIR}/batch/src)
  target_include_directories(solve_profile SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(solve_profile PRIVATE manobra_warnings manobra_bench ${OMPL_LIBRARIES})
endif()
# checkers_table: the field / FCL-only table of missions/bench/checkers.yaml from `manobra bench --db`
find_package(SQLite3 REQUIRED)
add_executable(checkers_table checkers_table.cpp)
target_link_libraries(checkers_table PRIVATE manobra_warnings SQLite::SQLite3)
