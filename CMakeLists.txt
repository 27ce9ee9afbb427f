cmake_minimum_required(VERSION 3.22)
project(manobra VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MANOBRA_BUILD_TESTS "Build the test suite" ON)
option(MANOBRA_BUILD_BENCH "Build the benchmarks" ON)
option(MANOBRA_WERROR "Treat warnings as errors" OFF)

# Warnings for manobra's own targets (not for third-party headers).
add_library(manobra_warnings INTERFACE)
target_compile_options(manobra_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(MANOBRA_WERROR)
  target_compile_options(manobra_warnings INTERFACE -Werror)
endif()

find_package(tl-expected REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(dynamicEDT3D REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)

add_subdirectory(mission)
add_subdirectory(world)
# add_subdirectory(planning)  # joins mission and world once both exist
add_subdirectory(cli)

if(MANOBRA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(MANOBRA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
