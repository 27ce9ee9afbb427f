# planning sources: OMPL only in these .cpp files and detail/ headers.
target_sources(manobra_planning PRIVATE
  geometry.cpp
  follower.cpp
  ompl_space.cpp
  planners.cpp
  plan.cpp)
if(TARGET manobra_world)
  target_sources(manobra_planning PRIVATE world_space.cpp)
endif()
target_include_directories(manobra_planning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
