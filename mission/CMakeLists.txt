# manobra::mission — the mission language, the registries, the model and the engine.
# Knows nothing of space, OMPL, FCL or OctoMap.
add_library(manobra_mission)
add_library(manobra::mission ALIAS manobra_mission)
set_target_properties(manobra_mission PROPERTIES OUTPUT_NAME manobra_mission EXPORT_NAME mission
                                                 POSITION_INDEPENDENT_CODE ON)
target_include_directories(manobra_mission PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(manobra_mission
  PUBLIC Threads::Threads
  PRIVATE manobra_warnings fmt::fmt nlohmann_json::nlohmann_json tl::expected)

add_subdirectory(src/builtins)
add_subdirectory(src/lang)
add_subdirectory(src/engine)
