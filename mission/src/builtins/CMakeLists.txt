target_sources(manobra_mission PRIVATE builtins.cpp)
