// Test helpers: load inline mission text with the real loader and run it in simulated time.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "manobra/mission/engine.h"
#include "manobra/mission/loader.h"
#include "manobra/mission/registry.h"
#include "manobra/mission/trace.h"

namespace manobra::mission::test {

constexpr Micros operator""_s(long double s) {
  return static_cast<Micros>(s * 1e6L + 0.5L);
}
constexpr Micros operator""_s(unsigned long long s) {
  return static_cast<Micros>(s) * 1'000'000;
}

/// The built-ins plus a few test entries whose behaviour is real (no canned results):
///   transitions yes/no (true/false) with an execute function that adds 1 to variable `n`;
///   transition boom (its test throws); action boom (its step throws); action boom_start;
///   action slow (submits JOB seconds of virtual work that sleeps WALL_MS and throws when THROW=1;
///   succeeds when the job is ready and done, fails when it failed);
Registry test_registry();

struct Run {
  RunResult result;
  std::vector<Event> events;
  std::string jsonl;
};

/// Loads `text` (fails the test on load errors) and runs it with `options`.
Run run_text(const std::string& text, RunOptions options = {}, const Registry* registry = nullptr);

/// Loads with the test registry; fails the test and returns nullopt on load errors.
std::optional<MissionModel> load(const std::string& text, const Registry& registry);

/// Times of the events of `kind` (optionally only those of `maneuver`).
std::vector<Micros> times(const std::vector<Event>& events, std::string_view kind,
                          std::string_view maneuver = {});

/// "event maneuver action transition target status" lines, one per event, for order checks.
std::vector<std::string> lines(const std::vector<Event>& events, Micros from = 0,
                               Micros to = INT64_MAX);

}  // namespace manobra::mission::test
