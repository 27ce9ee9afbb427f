# world sources
target_sources(manobra_world PRIVATE
  collision.cpp
  column.cpp
  connectivity.cpp
  distance.cpp
  field.cpp
  generators.cpp
  ground.cpp
  leaves.cpp
  map.cpp
  octree_reader.cpp
  prepared.cpp
  query.cpp
  shape_voxels.cpp
  vehicle.cpp
  voxels.cpp
  world.cpp)
target_include_directories(manobra_world PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# A prepared world's key holds a hash of the sources that build one, so that a build whose
# builder differs in any way never trusts a file another build wrote (kPreparedBuilderVersion
# says when the format or the builder changes on purpose). Editing one of them reconfigures.
set(builder_sources
  world.cpp field.cpp voxels.cpp map.cpp octree_reader.cpp prepared.cpp
  detail/snapshot.h detail/field_update.h detail/map_impl.h)
set(builder_text "")
foreach(source IN LISTS builder_sources)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${source} text)
  string(APPEND builder_text "${source}\n${text}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()
string(SHA256 builder_hash "${builder_text}")
string(SUBSTRING ${builder_hash} 0 16 builder_hash)
set_source_files_properties(prepared.cpp TARGET_DIRECTORY manobra_world PROPERTIES
  COMPILE_DEFINITIONS MANOBRA_BUILDER_SOURCES="${builder_hash}")
