# manobra::batch — batch mission tests: specs, child `manobra run` processes, verdicts, reports,
# sharding. Knows nothing of the engine's internals: it reads the children's traces.
add_library(manobra_batch
  src/spec.cpp
  src/spec_cases.cpp
  src/verdict.cpp
  src/runner.cpp
  src/file_lines.cpp
  src/report.cpp
  src/junit.cpp
  src/shard.cpp
)
add_library(manobra::batch ALIAS manobra_batch)
target_include_directories(manobra_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(manobra_batch
  PUBLIC manobra_support tl::expected
  PRIVATE manobra_warnings fmt::fmt nlohmann_json::nlohmann_json manobra_support_json)
