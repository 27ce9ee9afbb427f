# planning sources: OMPL only in these .cpp files and detail/ headers.
target_sources(manobra_planning PRIVATE
  geometry.cpp
  follower.cpp
  ompl_space.cpp
  detail/dubins_space.cpp
  planners.cpp
  plan.cpp)
if(TARGET manobra_world)
  target_sources(manobra_planning PRIVATE
    world_space.cpp
    flight.cpp
    binding.cpp
    register.cpp
    actions/fly.cpp
    actions/straight.cpp
    actions/curve.cpp
    actions/tunnel.cpp
    actions/goto.cpp
    actions/waypoints.cpp
    actions/home.cpp
    actions/hover.cpp
    transitions/progress.cpp
    transitions/obstacle_ahead.cpp
    transitions/path_blocked.cpp
    transitions/plan_failed.cpp
    transitions/near.cpp
    transitions/clearance_below.cpp
    transitions/battery_below.cpp
    transitions/low_light.cpp
    transitions/light_ok.cpp)
  # the run picture (cairo: PNG and SVG from one drawing)
  target_sources(manobra_planning PRIVATE picture/projection.cpp picture/canvas.cpp
    picture/draw.cpp picture/from_binding.cpp)
  target_link_libraries(manobra_planning PRIVATE PkgConfig::CAIRO)
  # scenario files (YAML)
  find_package(yaml-cpp REQUIRED)
  target_sources(manobra_planning PRIVATE scenario.cpp)
  target_link_libraries(manobra_planning PRIVATE yaml-cpp)
endif()
target_include_directories(manobra_planning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/../ompl/include)
