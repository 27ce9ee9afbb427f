# manobra::support — the ground floor every module stands on: located errors and readers (YAML and
# JSON through one located tree), bounded file reading, atomic writes, text helpers, child
# processes. Knows nothing of missions, maps or planning. yaml-cpp stays inside src/.
find_package(yaml-cpp REQUIRED)
add_library(manobra_support
  src/located.cpp
  src/tree.cpp
  src/reader.cpp
  src/files.cpp
  src/text.cpp
  src/process.cpp
  src/shard.cpp
)
add_library(manobra::support ALIAS manobra_support)
set_target_properties(manobra_support PROPERTIES EXPORT_NAME support POSITION_INDEPENDENT_CODE ON)
target_include_directories(manobra_support PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(manobra_support
  PUBLIC tl::expected
  PRIVATE $<BUILD_INTERFACE:manobra_warnings> fmt::fmt yaml-cpp)

# manobra::support_json — support's nlohmann seam (dump_json: JSON text under the one policy for
# bytes that are not UTF-8), for the modules that write JSON. Not installed, never in a public
# header.
add_library(manobra_support_json INTERFACE)
add_library(manobra::support_json ALIAS manobra_support_json)
target_include_directories(manobra_support_json INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/json/include>)
target_link_libraries(manobra_support_json INTERFACE manobra_support nlohmann_json::nlohmann_json)
