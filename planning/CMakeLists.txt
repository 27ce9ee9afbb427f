# manobra::planning — joins mission and world: OMPL-backed actions and transitions.
# OMPL stays inside src/.
add_library(manobra_planning)
add_library(manobra::planning ALIAS manobra_planning)
set_target_properties(manobra_planning PROPERTIES EXPORT_NAME planning POSITION_INDEPENDENT_CODE ON)
target_include_directories(manobra_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(manobra_planning
  PUBLIC manobra_mission manobra_support Eigen3::Eigen tl::expected
  PRIVATE manobra_warnings fmt::fmt nlohmann_json::nlohmann_json)
# The world binding is built once the world module is part of the tree.
if(TARGET manobra_world)
  target_link_libraries(manobra_planning PUBLIC manobra_world)
endif()
target_include_directories(manobra_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(manobra_planning PRIVATE ${OMPL_LIBRARIES})
add_subdirectory(src)

# manobra::planning_ompl — planning's OMPL seam, exported to the modules built on planning that
# drive OMPL themselves (benchmark/): the state spaces and checkers as OMPL types, the planner
# factory. Not installed and not a public header: OMPL stays out of every public interface.
add_library(manobra_planning_ompl INTERFACE)
add_library(manobra::planning_ompl ALIAS manobra_planning_ompl)
target_include_directories(manobra_planning_ompl INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/ompl/include>)
target_include_directories(manobra_planning_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(manobra_planning_ompl INTERFACE manobra_planning ${OMPL_LIBRARIES})
