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
  PRIVATE $<BUILD_INTERFACE:manobra_warnings> manobra_support fmt::fmt nlohmann_json::nlohmann_json
          tl::expected)

add_subdirectory(src/builtins)
add_subdirectory(src/lang)
add_subdirectory(src/engine)

# Installation: find_package(manobra) provides manobra::mission (see cmake/manobraConfig.cmake.in).
include(CMakePackageConfigHelpers)
install(TARGETS manobra_mission manobra_support EXPORT manobraTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT mission
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT mission)
install(DIRECTORY include/manobra DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT mission)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../support/include/manobra
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT mission)
install(EXPORT manobraTargets NAMESPACE manobra::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manobra COMPONENT mission)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/manobraConfig.cmake.in
  ${PROJECT_BINARY_DIR}/manobraConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manobra)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/manobraConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/manobraConfig.cmake
              ${PROJECT_BINARY_DIR}/manobraConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manobra COMPONENT mission)
