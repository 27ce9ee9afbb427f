// Fuzz target: the bench spec reader (problems × planners, YAML or JSON). Relative paths
// resolve against the shipped bench specs' directory; nothing is written. A spec read has
// problems and planners and positive limits; every error has a message.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/benchmark/spec.h"
#include "spec_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manobra::benchmark;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = parse_bench_spec(text, "fuzz.yaml", MANOBRA_SOURCE_DIR "/missions/bench");
  if (!r) {
    check_spec_errors(r.error(), "fuzz.yaml");
    return 0;
  }
  FUZZ_CHECK(!r->problems.empty() && !r->planners.empty());
  FUZZ_CHECK(r->runs > 0 && r->time_limit > 0 && r->memory_limit_mib > 0);
  // what the default budgets (time_limit × 100 000), the wall limit and the address space hold
  FUZZ_CHECK(r->time_limit <= 1e9 && r->memory_limit_mib <= double(std::uint64_t{1} << 30));
  for (const auto& p : r->problems) FUZZ_CHECK(!p.name.empty() && !p.action.empty());
  for (const auto& p : r->planners) {
    FUZZ_CHECK(!p.planner.empty() && !p.name.empty());
    (void)run_seed(r->seed, r->problems.front().name, p.name, 0);
  }
  return 0;
}
