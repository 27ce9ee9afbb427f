# Fixtures every test module shares (header-only), and the one source every test executable
# compiles: the prepared-map cache of the tests, under the build tree.
set(MANOBRA_TEST_CACHE ${PROJECT_BINARY_DIR}/test-cache CACHE INTERNAL "the tests' prepared-map cache")
add_library(manobra_test_common INTERFACE)
target_include_directories(manobra_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_sources(manobra_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/test_cache.cpp)
target_compile_definitions(manobra_test_common INTERFACE MANOBRA_TEST_CACHE="${MANOBRA_TEST_CACHE}")
target_link_libraries(manobra_test_common INTERFACE GTest::gtest)
