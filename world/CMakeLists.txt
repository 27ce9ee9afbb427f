# manobra::world — maps, vehicles, distance field, collision checking. OctoMap and FCL stay
# inside src/; public headers speak Eigen and manobra's own types only.
find_package(yaml-cpp REQUIRED)
add_library(manobra_world)
add_library(manobra::world ALIAS manobra_world)
set_target_properties(manobra_world PROPERTIES EXPORT_NAME world POSITION_INDEPENDENT_CODE ON)
target_include_directories(manobra_world PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(manobra_world
  PUBLIC manobra_support Eigen3::Eigen Threads::Threads tl::expected
  PRIVATE manobra_warnings fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)
target_include_directories(manobra_world SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(manobra_world PRIVATE ${OCTOMAP_LIBRARIES} fcl)
add_subdirectory(src)
