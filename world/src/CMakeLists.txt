# world sources
target_sources(manobra_world PRIVATE
  collision.cpp
  connectivity.cpp
  distance.cpp
  field.cpp
  generators.cpp
  map.cpp
  octree_reader.cpp
  prepared.cpp
  query.cpp
  vehicle.cpp
  voxels.cpp
  world.cpp)
target_include_directories(manobra_world PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
