// Shared test helper: which sanitizer the tests are built with, and how many times slower the
// sanitizer builds run. A bound on how long something may take (a wall limit, a lateness
// tolerance) scales by it; no test asserts speed.
#pragma once

namespace manobra::test {

// Built with AddressSanitizer, a child's memory limit is AddressSanitizer's RSS limit
// (support::spawn), not an address-space limit: it ends the child itself, with its own report.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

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
