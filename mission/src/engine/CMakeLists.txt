# The engine: mission runs, clocks, worker pool, trace, plugins.
target_sources(manobra_mission PRIVATE
  calls.cpp
  check.cpp
  clock.cpp
  context.cpp
  guard.cpp
  outcome.cpp
  plugin.cpp
  run.cpp
  state.cpp
  trace.cpp
  trace_file.cpp
  workers.cpp
)
target_link_libraries(manobra_mission PUBLIC ${CMAKE_DL_LIBS})
