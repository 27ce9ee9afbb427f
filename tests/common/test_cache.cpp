// Every test process, and every child it starts, keeps the prepared maps it makes in the build
// tree (MANOBRA_TEST_CACHE), never in the user's cache: the tests' maps are many and short-lived.
// Tests that are about the default cache location set XDG_CACHE_HOME themselves.
#include <cstdlib>

namespace {

const bool kTestCacheSet = [] { return ::setenv("XDG_CACHE_HOME", MANOBRA_TEST_CACHE, 1) == 0; }();

}  // namespace
