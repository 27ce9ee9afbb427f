# A project outside manobra's tree, built against the installed package.
cmake_minimum_required(VERSION 3.22)
project(manobra_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(manobra 0.1 REQUIRED)

# The example plugin, built here against the installed package too.
add_subdirectory(${MANOBRA_EXAMPLES}/plugin example_plugin)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE manobra::mission)
target_compile_definitions(consumer PRIVATE
  EXAMPLE_PLUGIN="$<TARGET_FILE:manobra_example_plugin>")
add_dependencies(consumer manobra_example_plugin)
