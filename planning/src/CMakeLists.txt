# planning sources: OMPL only in these .cpp files and detail/ headers.
target_sources(manobra_planning PRIVATE
  geometry.cpp
  follower.cpp
  ompl_space.cpp
  planners.cpp
  plan.cpp)
target_include_directories(manobra_planning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
