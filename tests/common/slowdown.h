// Shared test helper: how many times slower the sanitizer builds run. A bound on how long
// something may take (a wall limit, a lateness tolerance) scales by it; no test asserts speed.
#pragma once

namespace manobra::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kSlowdown = 5.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr double kSlowdown = 5.0;
#else
constexpr double kSlowdown = 1.0;
#endif
#else
constexpr double kSlowdown = 1.0;
#endif

}  // namespace manobra::test
