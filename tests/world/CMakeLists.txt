# tests for world
add_executable(manobra_world_tests
  bad_file_test.cpp
  collision_test.cpp
  column_test.cpp
  distance_test.cpp
  dynamic_test.cpp
  exactness_test.cpp
  generator_test.cpp
  map_test.cpp
  obstacle_updates_test.cpp
  prepared_test.cpp
  query_test.cpp
  shape_voxels_test.cpp
  connectivity_test.cpp
  test_maps.cpp
  vehicle_test.cpp)
target_link_libraries(manobra_world_tests PRIVATE manobra_warnings manobra_world fcl GTest::gtest_main fmt::fmt
  manobra_test_common)
# The exact shape tests are checked against FCL directly (world/src/detail/shape_voxels.h).
target_include_directories(manobra_world_tests PRIVATE ${MANOBRA_SOURCE_DIR}/world/src)
target_compile_definitions(manobra_world_tests PRIVATE MANOBRA_SOURCE_DIR="${MANOBRA_SOURCE_DIR}")
gtest_discover_tests(manobra_world_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
