# An example manobra plugin: adds the action `countdown` and the transition `odd_second`.
#
# Outside the manobra tree:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/manobra/is/installed && cmake --build build
#   manobra run mission.mis --plugin build/libmanobra_example_plugin.so
cmake_minimum_required(VERSION 3.22)
project(manobra_example_plugin LANGUAGES CXX)

if(NOT TARGET manobra::mission)
  find_package(manobra REQUIRED)
endif()

add_library(manobra_example_plugin MODULE example_plugin.cpp)
target_compile_features(manobra_example_plugin PRIVATE cxx_std_20)
target_link_libraries(manobra_example_plugin PRIVATE manobra::mission)
# Only the entry point needs to be visible.
set_target_properties(manobra_example_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                        VISIBILITY_INLINES_HIDDEN ON)
