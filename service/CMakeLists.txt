# manobra::service — `manobra serve`: missions submitted over HTTP (JSON API, Server-Sent Events),
# each run a supervised `manobra run` child, the runs kept in SQLite. Boost.Beast, SQLite and
# nlohmann/json stay inside src/; the header speaks plain types.
find_package(Boost 1.74 REQUIRED)
find_package(SQLite3 REQUIRED)
add_library(manobra_service
  src/service.cpp
  src/http.cpp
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
)
add_library(manobra::service ALIAS manobra_service)
target_include_directories(manobra_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(manobra_service PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(manobra_service
  PUBLIC manobra_support tl::expected
  PRIVATE manobra_warnings manobra_world Boost::headers Threads::Threads fmt::fmt
          nlohmann_json::nlohmann_json manobra_support_json SQLite::SQLite3)
