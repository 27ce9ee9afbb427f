# Fixtures every test module shares (header-only): scratch directories, file helpers, commands.
add_library(manobra_test_common INTERFACE)
target_include_directories(manobra_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(manobra_test_common INTERFACE GTest::gtest)
