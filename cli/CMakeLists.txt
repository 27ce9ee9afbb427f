# The manobra executable: one small file per subcommand; no logic of its own.
add_executable(manobra
  batch.cpp
  bench.cpp
  check.cpp
  mission_log.cpp
  graph.cpp
  list.cpp
  interrupt.cpp
  main.cpp
  output.cpp
  progress.cpp
  map.cpp
  plugins.cpp
  run.cpp
  serve.cpp
  world_options.cpp
)
target_link_libraries(manobra PRIVATE manobra_warnings manobra_mission manobra_world CLI11::CLI11 fmt::fmt
                                      nlohmann_json::nlohmann_json)
target_link_libraries(manobra PRIVATE manobra_batch)
target_link_libraries(manobra PRIVATE manobra_planning)
target_link_libraries(manobra PRIVATE manobra_benchmark manobra_service manobra_support manobra_support_json)
install(TARGETS manobra RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# CLI11, fmt, nlohmann/json and Eigen are most of each subcommand's compile time: parsed once.
target_precompile_headers(manobra PRIVATE <CLI/CLI.hpp> <fmt/format.h> <nlohmann/json.hpp>
                          <Eigen/Core> <iostream>)
