# manobra::planning — joins mission and world: OMPL-backed actions and transitions.
# OMPL stays inside src/.
add_library(manobra_planning)
add_library(manobra::planning ALIAS manobra_planning)
set_target_properties(manobra_planning PROPERTIES EXPORT_NAME planning POSITION_INDEPENDENT_CODE ON)
target_include_directories(manobra_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(manobra_planning
  PUBLIC manobra_mission Eigen3::Eigen tl::expected
  PRIVATE manobra_warnings fmt::fmt nlohmann_json::nlohmann_json)
# The world binding is built once the world module is part of the tree.
if(TARGET manobra_world)
  target_link_libraries(manobra_planning PUBLIC manobra_world)
endif()
target_include_directories(manobra_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(manobra_planning PRIVATE ${OMPL_LIBRARIES})
add_subdirectory(src)
# manobra::bench (src/bench): `manobra bench`, OMPL's Benchmark over planning's spaces
add_subdirectory(src/bench)
