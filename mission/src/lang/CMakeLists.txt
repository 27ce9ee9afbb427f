# The mission language: lexer, parser, builder, loader, diagnostics, values, registry.
target_sources(manobra_mission PRIVATE
  analysis.cpp
  builder.cpp
  diagnostic_sink.cpp
  diagnostics.cpp
  files.cpp
  flat_memory.cpp
  graph.cpp
  include_expander.cpp
  lexer.cpp
  model.cpp
  loader.cpp
  param_binder.cpp
  param_spec.cpp
  params.cpp
  parser.cpp
  registry.cpp
  resolve.cpp
  value.cpp
)
