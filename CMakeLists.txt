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
  # GCC 12's flow warnings misfire inside libstdc++'s std::string at -O2 (GCC bugs 105329,
  # 105651): whether `std::string(PATH) + "..."` warns depends on the length of the build path.
  # They stay warnings there, never errors, so a build does not fail by where it was cloned.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(manobra_warnings INTERFACE -Wno-error=array-bounds
                           -Wno-error=stringop-overflow -Wno-error=restrict)
  endif()
endif()

# Sanitizers for every target of the build (manobra's own code; system libraries stay as they are):
# -DMANOBRA_SANITIZE=address,undefined or -DMANOBRA_SANITIZE=thread. UB is an error, not a report.
set(MANOBRA_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for the whole build")
if(MANOBRA_SANITIZE)
  add_compile_options(-fsanitize=${MANOBRA_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MANOBRA_SANITIZE})
  if(MANOBRA_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

# libFuzzer targets (tests/fuzz, docs/fuzzing.md): clang only; every library is built with coverage
# instrumentation, ASan and UBSan so that the fuzzers see into the readers.
option(MANOBRA_BUILD_FUZZ "Build the libFuzzer executables (needs clang)" OFF)
if(MANOBRA_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MANOBRA_BUILD_FUZZ needs clang: CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(tl-expected REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# cairo draws the pictures a run and a benchmark leave behind (PNG and SVG from one drawing)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# libpng writes the run picture's PNG at zlib's fastest level (planning/src/picture/png.cpp)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

include(GNUInstallDirs)

# The floors: support → mission, world → planning → batch, benchmark, service → cli.
add_subdirectory(support)
add_subdirectory(mission)
add_subdirectory(world)
add_subdirectory(planning)
add_subdirectory(batch)
add_subdirectory(benchmark)
add_subdirectory(service)
add_subdirectory(cli)

if(MANOBRA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# Google Benchmark programs (perf/): never run as tests; their figures go in the docs.
if(MANOBRA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(perf)
endif()
