// Jobs of a spec, and the jobs of one shard.
#include "manobra/batch/shard.h"

namespace manobra::batch {

std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Passed:
      return "passed";
    case Verdict::Failed:
      return "failed";
    case Verdict::Crashed:
      return "crashed";
    case Verdict::TimedOut:
      return "timed_out";
    case Verdict::OutOfMemory:
      return "out_of_memory";
    case Verdict::Error:
      return "error";
  }
  return "error";
}

std::optional<Verdict> parse_verdict(std::string_view s) {
  for (const auto v : {Verdict::Passed, Verdict::Failed, Verdict::Crashed, Verdict::TimedOut,
                       Verdict::OutOfMemory, Verdict::Error})
    if (verdict_name(v) == s) return v;
  return std::nullopt;
}

std::vector<Job> all_jobs(const Spec& spec) {
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < spec.cases.size(); ++c)
    for (const auto seed : spec.cases[c].seeds)
      jobs.push_back({jobs.size(), c, spec.cases[c].name, seed});
  return jobs;
}

std::vector<Job> select_shard(const std::vector<Job>& jobs, const Shard& shard) {
  std::vector<Job> out;
  for (const auto& j : jobs)
    if (support::in_shard(j.index, shard)) out.push_back(j);
  return out;
}

}  // namespace manobra::batch
