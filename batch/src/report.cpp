// The JSON results file, the summary table and merging shards.
#include "manobra/batch/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <type_traits>

#include "manobra/support/json.h"

namespace manobra::batch {

using nlohmann::json;

Totals totals(const std::vector<JobResult>& results) {
  Totals t;
  for (const auto& r : results) {
    ++t.jobs;
    switch (r.verdict) {
      case Verdict::Passed:
        ++t.passed;
        break;
      case Verdict::Failed:
        ++t.failed;
        break;
      case Verdict::Crashed:
        ++t.crashed;
        break;
      case Verdict::TimedOut:
        ++t.timed_out;
        break;
      case Verdict::OutOfMemory:
        ++t.out_of_memory;
        break;
      case Verdict::Error:
        ++t.errors;
        break;
    }
  }
  return t;
}

namespace {

json results_json(const Results& r) {
  json jobs = json::array();
  for (const auto& j : r.jobs) {
    json o;
    o["index"] = j.job.index;
    o["case"] = j.job.case_name;
    o["seed"] = j.job.seed;
    o["verdict"] = verdict_name(j.verdict);
    o["result"] = j.result;
    o["mission_time"] = j.mission_time;
    o["wall_time"] = j.wall_time;
    o["exit_code"] = j.exit_code;
    o["signal"] = j.signal;
    o["failures"] = j.failures;
    o["trace_file"] = j.trace_file;
    o["trace_hash"] = j.trace_hash;
    o["trace_bytes"] = j.trace_bytes;
    o["trace_tail"] = j.trace_tail;
    o["output_tail"] = j.output_tail;
    jobs.push_back(std::move(o));
  }
  const Totals t = totals(r.jobs);
  return json{{"format", "manobra-batch-results"},
              {"version", 1},
              {"spec", r.spec},
              {"spec_hash", r.spec_hash},
              {"cases", r.cases},
              {"total_jobs", r.total_jobs},
              {"shard", {{"index", r.shard.index}, {"count", r.shard.count}}},
              {"wall_time", r.wall_time},
              {"totals",
               {{"jobs", t.jobs},
                {"passed", t.passed},
                {"failed", t.failed},
                {"crashed", t.crashed},
                {"timed_out", t.timed_out},
                {"out_of_memory", t.out_of_memory},
                {"errors", t.errors}}},
              {"jobs", std::move(jobs)}};
}

struct Reader {
  std::string error;
  template <typename T>
  T get(const json& o, const std::string& key, const std::string& path) {
    if (!error.empty()) return T{};
    if (!o.is_object() || !o.contains(key)) {
      error = fmt::format("{}{} is missing", path, key);
      return T{};
    }
    try {
      // nlohmann converts -1 to an unsigned type without a word (to 2^64 - 1): an index, a
      // count or a seed must be written as a whole number >= 0.
      if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) {
        if (o.at(key).is_number() && !o.at(key).is_number_unsigned()) {
          error = fmt::format("{}{} must be a whole number >= 0", path, key);
          return T{};
        }
      }
      return o.at(key).get<T>();
    } catch (const json::exception&) {
      error = fmt::format("{}{} has the wrong type", path, key);
      return T{};
    }
  }
};

tl::expected<Results, std::string> results_from(const json& j) {
  Reader rd;
  Results r;
  if (rd.get<std::string>(j, "format", "") != "manobra-batch-results" && rd.error.empty())
    return tl::unexpected(std::string("not a manobra batch results file (format)"));
  if (rd.get<int>(j, "version", "") != 1 && rd.error.empty())
    return tl::unexpected(std::string("unsupported results version"));
  r.spec = rd.get<std::string>(j, "spec", "");
  r.spec_hash = rd.get<std::string>(j, "spec_hash", "");
  r.cases = rd.get<std::vector<std::string>>(j, "cases", "");
  r.total_jobs = rd.get<std::size_t>(j, "total_jobs", "");
  r.wall_time = rd.get<double>(j, "wall_time", "");
  const json shard = rd.get<json>(j, "shard", "");
  r.shard.index = rd.get<std::size_t>(shard, "index", "shard.");
  r.shard.count = rd.get<std::size_t>(shard, "count", "shard.");
  const json jobs = rd.get<json>(j, "jobs", "");
  if (!rd.error.empty()) return tl::unexpected(rd.error);
  if (!jobs.is_array()) return tl::unexpected(std::string("jobs is not a list"));
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const std::string p = fmt::format("jobs[{}].", i);
    const json& o = jobs[i];
    JobResult x;
    x.job.index = rd.get<std::size_t>(o, "index", p);
    x.job.case_name = rd.get<std::string>(o, "case", p);
    x.job.seed = rd.get<std::uint64_t>(o, "seed", p);
    const auto v = parse_verdict(rd.get<std::string>(o, "verdict", p));
    x.result = rd.get<std::string>(o, "result", p);
    x.mission_time = rd.get<double>(o, "mission_time", p);
    x.wall_time = rd.get<double>(o, "wall_time", p);
    x.exit_code = rd.get<int>(o, "exit_code", p);
    x.signal = rd.get<std::string>(o, "signal", p);
    x.failures = rd.get<std::vector<std::string>>(o, "failures", p);
    x.trace_file = rd.get<std::string>(o, "trace_file", p);
    x.trace_hash = rd.get<std::string>(o, "trace_hash", p);
    x.trace_bytes = rd.get<std::uint64_t>(o, "trace_bytes", p);
    x.trace_tail = rd.get<std::vector<std::string>>(o, "trace_tail", p);
    x.output_tail = rd.get<std::vector<std::string>>(o, "output_tail", p);
    if (!rd.error.empty()) return tl::unexpected(rd.error);
    if (!v) return tl::unexpected(fmt::format("{}verdict is not a verdict", p));
    x.verdict = *v;
    const auto it = std::find(r.cases.begin(), r.cases.end(), x.job.case_name);
    if (it == r.cases.end())
      return tl::unexpected(fmt::format("{}case \"{}\" is not among cases", p, x.job.case_name));
    x.job.case_index = static_cast<std::size_t>(it - r.cases.begin());
    r.jobs.push_back(std::move(x));
  }
  return r;
}

}  // namespace

std::string summary_table(const Results& r) {
  struct Row {
    std::vector<const JobResult*> jobs;
  };
  std::map<std::size_t, Row> rows;
  for (const auto& j : r.jobs) rows[j.job.case_index].jobs.push_back(&j);
  std::size_t width = 4;
  for (const auto& c : r.cases) width = std::max(width, c.size());
  std::string out = fmt::format("{:<{}}  {:>5} {:>6} {:>6} {:>7} {:>9} {:>4} {:>6} {:>10} {:>12}\n",
                                "case", width, "runs", "passed", "failed", "crashed", "timed_out",
                                "oom", "errors", "wall(s)", "mission(s)");
  for (const auto& [index, row] : rows) {
    std::vector<JobResult> copy;
    double wall = 0, mission = 0;
    for (const auto* j : row.jobs) {
      copy.push_back(*j);
      wall += j->wall_time;
      mission = std::max(mission, j->mission_time);
    }
    const Totals t = totals(copy);
    out += fmt::format("{:<{}}  {:>5} {:>6} {:>6} {:>7} {:>9} {:>4} {:>6} {:>10.3f} {:>12g}\n",
                       r.cases.at(index), width, t.jobs, t.passed, t.failed, t.crashed, t.timed_out,
                       t.out_of_memory, t.errors, wall, mission);
  }
  const Totals t = totals(r.jobs);
  out += fmt::format(
      "{} job(s): {} passed, {} failed, {} crashed, {} timed out, {} out of "
      "memory, {} error(s)\n",
      t.jobs, t.passed, t.failed, t.crashed, t.timed_out, t.out_of_memory, t.errors);
  return out;
}

std::string to_json(const Results& r) {
  // One policy for bytes that are not UTF-8: U+FFFD, so that the file stays valid JSON.
  return support::dump_json(results_json(r), 2) + "\n";
}

tl::expected<Results, std::string> results_from_json(std::string_view text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return tl::unexpected(fmt::format("not JSON ({})", e.what()));
  }
  return results_from(j);
}

tl::expected<Results, std::string> merge(const std::vector<Results>& shards) {
  if (shards.empty()) return tl::unexpected(std::string("nothing to merge"));
  const Results& first = shards.front();
  Results m;
  m.spec = first.spec;
  m.spec_hash = first.spec_hash;
  m.cases = first.cases;
  m.total_jobs = first.total_jobs;
  m.shard = {0, 1, "merge"};
  std::set<std::size_t> seen_shards;
  std::set<std::size_t> seen_jobs;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const Results& s = shards[i];
    if (s.spec_hash != first.spec_hash || s.cases != first.cases ||
        s.total_jobs != first.total_jobs)
      return tl::unexpected(fmt::format("result {} comes from another spec ({} {}, not {} {})",
                                        i + 1, s.spec, s.spec_hash, first.spec, first.spec_hash));
    if (s.shard.count != first.shard.count)
      return tl::unexpected(fmt::format("result {} is shard {} of {}, the first of {}", i + 1,
                                        s.shard.index, s.shard.count, first.shard.count));
    if (s.shard.index >= s.shard.count)
      return tl::unexpected(
          fmt::format("result {} names shard {} of {}", i + 1, s.shard.index, s.shard.count));
    if (!seen_shards.insert(s.shard.index).second)
      return tl::unexpected(
          fmt::format("shard {} of {} is given twice", s.shard.index, s.shard.count));
    for (const auto& j : s.jobs) {
      if (!seen_jobs.insert(j.job.index).second)
        return tl::unexpected(fmt::format("job {} ({} seed {}) is given twice", j.job.index,
                                          j.job.case_name, j.job.seed));
      // Every job of the spec once, each in the shard that runs it: with the count checked
      // below, no job is lost.
      if (j.job.index >= m.total_jobs)
        return tl::unexpected(fmt::format("job {} ({} seed {}) is not a job of the spec's {}",
                                          j.job.index, j.job.case_name, j.job.seed, m.total_jobs));
      if (s.shard.count > 1 && j.job.index % s.shard.count != s.shard.index)
        return tl::unexpected(fmt::format("job {} ({} seed {}) is not one of shard {} of {}",
                                          j.job.index, j.job.case_name, j.job.seed, s.shard.index,
                                          s.shard.count));
      m.jobs.push_back(j);
    }
    m.wall_time += s.wall_time;
  }
  for (std::size_t i = 0; i < first.shard.count; ++i)
    if (!seen_shards.count(i))
      return tl::unexpected(fmt::format("shard {} of {} is missing", i, first.shard.count));
  if (m.jobs.size() != m.total_jobs)
    return tl::unexpected(
        fmt::format("the shards hold {} of the spec's {} jobs (an interrupted "
                    "shard?)",
                    m.jobs.size(), m.total_jobs));
  std::sort(m.jobs.begin(), m.jobs.end(),
            [](const JobResult& a, const JobResult& b) { return a.job.index < b.job.index; });
  return m;
}

}  // namespace manobra::batch
