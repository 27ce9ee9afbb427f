// Fuzz target: the batch spec reader (YAML or JSON cases and expectations). Relative paths
// resolve against the shipped specs' directory, so the seeds' missions exist; nothing is
// written. A spec read has named cases with seeds and positive limits; every error has a message.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/batch/spec.h"
#include "manobra/support/limits.h"
#include "manobra/support/text.h"
#include "spec_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manobra::batch;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = parse_spec(text, "fuzz.yaml", MANOBRA_SOURCE_DIR "/missions/batch");
  if (!r) {
    check_spec_errors(r.error(), "fuzz.yaml");
    return 0;
  }
  FUZZ_CHECK(r->hash == manobra::support::fnv1a(text));
  std::uint64_t jobs = 0;
  for (const auto& c : r->cases) {
    FUZZ_CHECK(!c.name.empty() && !c.mission.empty() && !c.seeds.empty());
    FUZZ_CHECK(c.time_limit >= 0 && c.wall_limit > 0);
    // what the child's --until microseconds, --step and RLIMIT_AS bytes hold
    FUZZ_CHECK(c.time_limit <= 1e9 && c.wall_limit <= 1e9);
    FUZZ_CHECK(c.step >= manobra::support::kMinStepSeconds &&
               c.step <= manobra::support::kMaxStepSeconds);
    FUZZ_CHECK(c.memory_limit_mib <= (std::uint64_t{1} << 30));
    // one trace file per seed: no seed twice
    FUZZ_CHECK(std::set<std::uint64_t>(c.seeds.begin(), c.seeds.end()).size() == c.seeds.size());
    jobs += c.seeds.size();
  }
  FUZZ_CHECK(jobs <= manobra::support::kMaxJobs);
  return 0;
}
