// manobra bench SPEC [--log PATH] [--db PATH] [--report DIR] [--shard-index I --shard-count N],
// manobra bench merge LOG… [--log PATH] [--db PATH] [--report DIR]: planner benchmarks and
// their shards joined; the work is in manobra::benchmark (benchmark/).
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "interrupt.h"
#include "manobra/benchmark/merge.h"
#include "manobra/benchmark/run.h"
#include "manobra/benchmark/spec.h"
#include "manobra/support/files.h"
#include "manobra/support/shard.h"
#include "output.h"
#include "progress.h"
#include "world_options.h"

namespace manobra::cli {

namespace {

namespace fs = std::filesystem;
using namespace manobra::benchmark;

struct BenchArgs {
  std::string spec;
  std::string log;
  std::string db;
  std::string report;
  std::optional<std::uint32_t> seed;
  std::optional<unsigned> runs;
  std::optional<std::size_t> shard_index, shard_count;
  std::vector<std::string> merge_inputs;  ///< `bench merge`: the shards' OMPL logs
  std::string cache;                      ///< --cache DIR
  bool no_cache = false;
};

/// The log of experiment `i` of `n`: PATH itself for one, PATH's stem + ".PROBLEM" + extension
/// for several (OMPL's log holds one experiment).
fs::path log_path(const fs::path& path, const Experiment& e, std::size_t n) {
  if (n == 1) return path;
  fs::path p = path;
  p.replace_filename(path.stem().string() + "." + e.problem + path.extension().string());
  return p;
}

bool write_file(const fs::path& path, const std::string& text) {
  return write_output(path, text, "manobra bench", Directories::Create);
}

/// The bench's progress: solved and crashed counts, crashes printed above the bar.
class BenchProgress {
 public:
  void on(const RunEvent& e) {
    if (e.outcome != RunOutcome::Completed) ++crashed_;
    if (e.solved) ++solved_;
    const std::string plain =
        fmt::format("{} {} run {}: {} ({:.3f} s)", e.problem, e.planner, e.run,
                    e.outcome == RunOutcome::Completed ? (e.solved ? "solved" : "not solved")
                                                       : std::string(run_outcome_name(e.outcome)),
                    e.seconds);
    const std::string notable = e.outcome == RunOutcome::Completed
                                    ? std::string()
                                    : fmt::format("{} {} run {}: {}", e.problem, e.planner, e.run,
                                                  run_outcome_name(e.outcome));
    line_.advance(e.done, e.total, solved_, crashed_, plain, notable,
                  fmt::format("{} {}", e.problem, e.planner));
  }

 private:
  std::size_t solved_ = 0, crashed_ = 0;
  ProgressLine line_{"solved", "crashed"};
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::string summary(const BenchResults& r) {
  std::string out =
      fmt::format("{:<24} {:<24} {:>5} {:>7} {:>7} {:>10} {:>10} {:>10}\n", "problem", "planner",
                  "runs", "solved", "crashed", "time(s)", "length(m)", "clear.(m)");
  for (const auto& e : r.experiments)
    for (const auto& p : e.planners) {
      std::size_t solved = 0, crashed = 0;
      std::vector<double> t, len, clr;
      for (const auto& run : p.runs) {
        const auto get = [&](const char* key) -> std::optional<double> {
          const auto it = run.find(key);
          if (it == run.end() || it->second.empty()) return std::nullopt;
          try {
            return std::stod(it->second);
          } catch (const std::exception&) {
            return std::nullopt;
          }
        };
        if (run.count("crash STRING")) ++crashed;
        if (get("solved BOOLEAN").value_or(0) == 1) {
          ++solved;
          if (auto v = get("simplified solution length REAL"))
            len.push_back(*v);
          else if (auto u = get("solution length REAL"))
            len.push_back(*u);
          if (auto v = get("min clearance REAL")) clr.push_back(*v);
        }
        if (auto v = get("time REAL")) t.push_back(*v);
      }
      out += fmt::format("{:<24} {:<24} {:>5} {:>7} {:>7} {:>10.4f} {:>10.2f} {:>10.3f}\n",
                         e.problem, p.name.substr(std::string("geometric_").size()), p.runs.size(),
                         solved, crashed, median(t), median(len), median(clr));
    }
  return out;
}

/// --log, --db and --report from the experiments; false when one could not be written.
bool write_outputs(const BenchArgs& a, const std::vector<Experiment>& experiments) {
  bool ok = true;
  if (!a.log.empty())
    for (const auto& e : experiments) {
      const fs::path p = log_path(a.log, e, experiments.size());
      ok = write_file(p, ompl_log(e)) && ok;
      std::cerr << "OMPL log: " << p.string() << '\n';
    }
  if (!a.db.empty()) {
    if (auto w = write_database(experiments, a.db); !w) {
      std::cerr << "manobra bench: " << w.error() << '\n';
      ok = false;
    } else {
      std::cerr << "database: " << a.db << '\n';
    }
  }
  if (!a.report.empty()) {
    if (auto w = write_report(experiments, a.report); !w) {
      std::cerr << "manobra bench: " << w.error() << '\n';
      ok = false;
    } else {
      std::cerr << "report: " << (fs::path(a.report) / "index.html").string() << '\n';
    }
  }
  return ok;
}

/// --log and --db are neither an input nor one file.
bool outputs_apart_of(const BenchArgs& a, const std::vector<NamedPath>& inputs) {
  std::vector<NamedPath> outputs;
  if (!a.log.empty()) outputs.push_back({"--log", a.log});
  if (!a.db.empty()) outputs.push_back({"--db", a.db});
  return outputs_apart(inputs, outputs, "manobra bench");
}

int run_bench_command(const BenchArgs& a) {
  if (a.spec.empty()) {
    std::cerr << "manobra bench: a SPEC file is required (or `bench merge LOG…`)\n";
    return 2;
  }
  if (!outputs_apart_of(a, {{"the spec", a.spec}})) return 2;
  const auto shard =
      support::resolve_shard(a.shard_index, a.shard_count, support::process_environment());
  if (!shard) {
    std::cerr << "manobra bench: " << shard.error() << '\n';
    return 2;
  }
  auto spec = load_bench_spec(a.spec);
  if (!spec) {
    for (const auto& e : spec.error()) std::cerr << support::format_error(e) << '\n';
    return 2;
  }
  if (a.seed) spec->seed = *a.seed;
  if (a.runs) spec->runs = *a.runs;
  std::cerr << fmt::format(
      "{}: {} problem(s) x {} planner(s) x {} run(s), {:g} s and {:g} MiB "
      "per run, seed {}{}\n",
      a.spec, spec->problems.size(), spec->planners.size(), spec->runs, spec->time_limit,
      spec->memory_limit_mib, spec->seed,
      shard->count > 1
          ? fmt::format(", shard {} of {} ({})", shard->index, shard->count, shard->source)
          : std::string());
  StopFlag stop;
  BenchProgress view;
  BenchOptions o;
  o.progress = [&](const RunEvent& e) { view.on(e); };
  o.stop = &stop.flag();
  o.shard = *shard;
  o.cache = cache_options(a.cache, a.no_cache);
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_bench(*spec, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r) {
    for (const auto& e : r.error()) std::cerr << support::format_error(e) << '\n';
    return 2;
  }
  for (const auto& s : r->skipped) std::cerr << "skipped " << s << '\n';
  for (const auto& w : r->warnings) std::cerr << "manobra bench: warning: " << w << '\n';
  std::cout << summary(*r);
  const std::size_t completed = r->runs - r->crashed;
  std::cout << fmt::format(
      "{} run(s), {} crashed; wall time {:.3f} s; bench overhead per run outside the planner "
      "{:.2f} ms\n",
      r->runs, r->crashed, wall,
      completed ? r->overhead_seconds / static_cast<double>(completed) * 1e3 : 0.0);
  const bool ok = write_outputs(a, r->experiments);
  if (!ok) return 1;
  if (r->interrupted) {
    std::cerr << fmt::format("manobra bench: interrupted after {} run(s)\n", r->runs);
    return 3;
  }
  return 0;
}

int run_merge(const BenchArgs& a) {
  std::vector<NamedPath> inputs;
  for (const auto& path : a.merge_inputs) inputs.push_back({"a shard's log", path});
  if (!outputs_apart_of(a, inputs)) return 2;
  std::vector<Experiment> parts;
  for (const auto& path : a.merge_inputs) {
    const auto text = support::read_file(path);
    if (!text) {
      std::cerr << "manobra bench merge: " << support::format_file_error(text.error()) << '\n';
      return 2;
    }
    auto e = parse_ompl_log(*text, path);
    if (!e) {
      std::cerr << "manobra bench merge: " << e.error() << '\n';
      return 2;
    }
    parts.push_back(std::move(*e));
  }
  const auto merged = merge_shards(parts);
  if (!merged) {
    std::cerr << "manobra bench merge: " << merged.error() << '\n';
    return 2;
  }
  BenchResults r;
  r.experiments = *merged;
  for (const auto& e : r.experiments)
    for (const auto& p : e.planners) {
      r.runs += p.runs.size();
      for (const auto& run : p.runs) r.crashed += run.count("crash STRING");
    }
  std::cout << summary(r);
  std::cout << fmt::format("{} shard log(s), {} experiment(s), {} run(s), {} crashed\n",
                           parts.size(), r.experiments.size(), r.runs, r.crashed);
  return write_outputs(a, r.experiments) ? 0 : 1;
}

}  // namespace

Runner setup_bench(CLI::App& sub) {
  auto a = std::make_shared<BenchArgs>();
  sub.add_option("spec", a->spec, "bench spec (YAML or JSON; docs/bench.md)");
  sub.add_option("--log", a->log,
                 "OMPL benchmark log (several problems: PATH's stem + .PROBLEM + extension)");
  sub.add_option("--db", a->db,
                 "SQLite database for Planner Arena (ompl_benchmark_statistics schema)");
  sub.add_option("--report", a->report, "directory for the report (index.html, SVG and PNG plots)");
  sub.add_option("--seed", a->seed, "override the spec's seed (1..4294967295)")
      ->check(CLI::Range(1u, 4294967295u));
  sub.add_option("--runs", a->runs, "override the spec's runs per planner")
      ->check(CLI::Range(1u, 100000u));
  sub.add_option("--shard-index", a->shard_index,
                 "run only this shard's runs (default from SLURM_ARRAY_TASK_ID …)");
  sub.add_option("--shard-count", a->shard_count, "number of shards")->check(CLI::PositiveNumber);
  add_cache_options(sub, a->cache, a->no_cache);
  auto* merge = sub.add_subcommand("merge", "join the OMPL logs of a bench's shards into one");
  merge->add_option("LOG", a->merge_inputs, "the shards' OMPL logs (--log of each shard)")
      ->required()
      ->check(CLI::ExistingFile);
  merge->add_option("--log", a->log, "the merged OMPL log (several problems: as bench --log)");
  merge->add_option("--db", a->db, "the merged SQLite database for Planner Arena");
  merge->add_option("--report", a->report, "directory for the merged report");
  return [a, merge] { return merge->parsed() ? run_merge(*a) : run_bench_command(*a); };
}

}  // namespace manobra::cli
