# manobra::service — `manobra serve`: missions submitted over HTTP (JSON API, Server-Sent Events),
# each run a supervised `manobra run` child, the runs kept in SQLite. Boost.Beast, SQLite and
# nlohmann/json stay inside src/; the header speaks plain types.
find_package(Boost 1.74 REQUIRED)
find_package(SQLite3 REQUIRED)
add_library(manobra_service
  src/service.cpp
  src/http.cpp
  src/live.cpp
  src/api.cpp
  src/requests.cpp
  src/events.cpp
  src/runs.cpp
  src/store.cpp
  src/paths.cpp
  src/body.cpp
  src/pause.cpp
  src/progress.cpp
  src/metrics.cpp
  src/static_files.cpp
  src/voxels.cpp
)
add_library(manobra::service ALIAS manobra_service)
target_include_directories(manobra_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(manobra_service PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(manobra_service
  PUBLIC manobra_support tl::expected
  PRIVATE manobra_world manobra_mission
  PRIVATE manobra_warnings Boost::headers Threads::Threads fmt::fmt nlohmann_json::nlohmann_json
          manobra_support_json SQLite::SQLite3)
# A build tree serves the page from the sources; an installed binary from share/manobra/web.
set_source_files_properties(src/service.cpp PROPERTIES
  COMPILE_DEFINITIONS "MANOBRA_WEB_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/web\"")
# The page and the library files it imports (scripts/install-deps.sh puts them in node_modules).
install(FILES web/index.html web/style.css web/favicon.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/manobra/web)
install(DIRECTORY web/js/ DESTINATION ${CMAKE_INSTALL_DATADIR}/manobra/web/js FILES_MATCHING PATTERN "*.js")
foreach(file three/build/three.module.js three/build/three.core.js
             three/examples/jsm/controls/OrbitControls.js @hpcc-js/wasm-graphviz/dist/index.js)
  get_filename_component(dir ${file} DIRECTORY)
  install(FILES web/node_modules/${file} OPTIONAL
          DESTINATION ${CMAKE_INSTALL_DATADIR}/manobra/web/node_modules/${dir})
endforeach()
