# Tests mirror the modules. Each module's directory adds its own executables.
set(MANOBRA_SOURCE_DIR ${PROJECT_SOURCE_DIR})
add_subdirectory(mission)
add_subdirectory(world)
add_subdirectory(planning)
add_subdirectory(cli)
add_subdirectory(batch)
add_subdirectory(bench)
add_subdirectory(fuzz)  # replay of the fuzz corpora and regressions (tests/fuzz)
