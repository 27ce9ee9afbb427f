// manobra bench SPEC [--log PATH] [--db PATH] [--report DIR]: planner benchmarks; the work is
// in manobra::benchmark (benchmark/).
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "manobra/benchmark/run.h"
#include "manobra/benchmark/spec.h"
#include "interrupt.h"
#include "output.h"
#include "progress.h"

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
    const std::string plain = fmt::format(
        "{} {} run {}: {} ({:.3f} s)", e.problem, e.planner, e.run,
        e.outcome == RunOutcome::Completed ? (e.solved ? "solved" : "not solved")
                                           : std::string(run_outcome_name(e.outcome)),
        e.seconds);
    const std::string notable =
        e.outcome == RunOutcome::Completed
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

int run_bench_command(const BenchArgs& a) {
  std::vector<NamedPath> inputs, outputs;
  inputs.push_back({"the spec", a.spec});
  if (!a.log.empty()) outputs.push_back({"--log", a.log});
  if (!a.db.empty()) outputs.push_back({"--db", a.db});
  if (!outputs_apart(inputs, outputs, "manobra bench")) return 2;
  auto spec = load_bench_spec(a.spec);
  if (!spec) {
    for (const auto& e : spec.error()) std::cerr << support::format_error(e) << '\n';
    return 2;
  }
  if (a.seed) spec->seed = *a.seed;
  if (a.runs) spec->runs = *a.runs;
  std::cerr << fmt::format(
      "{}: {} problem(s) x {} planner(s) x {} run(s), {:g} s and {:g} MiB "
      "per run, seed {}\n",
      a.spec, spec->problems.size(), spec->planners.size(), spec->runs, spec->time_limit,
      spec->memory_limit_mib, spec->seed);
  StopFlag stop;
  BenchProgress view;
  BenchOptions o;
  o.progress = [&](const RunEvent& e) { view.on(e); };
  o.stop = &stop.flag();
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_bench(*spec, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r) {
    for (const auto& e : r.error()) std::cerr << support::format_error(e) << '\n';
    return 2;
  }
  for (const auto& s : r->skipped) std::cerr << "skipped " << s << '\n';
  std::cout << summary(*r);
  const std::size_t completed = r->runs - r->crashed;
  std::cout << fmt::format(
      "{} run(s), {} crashed; wall time {:.3f} s; bench overhead per run outside the planner "
      "{:.2f} ms\n",
      r->runs, r->crashed, wall,
      completed ? r->overhead_seconds / static_cast<double>(completed) * 1e3 : 0.0);
  bool ok = true;
  if (!a.log.empty())
    for (const auto& e : r->experiments) {
      const fs::path p = log_path(a.log, e, r->experiments.size());
      ok = write_file(p, ompl_log(e)) && ok;
      std::cerr << "OMPL log: " << p.string() << '\n';
    }
  if (!a.db.empty()) {
    if (auto w = write_database(r->experiments, a.db); !w) {
      std::cerr << "manobra bench: " << w.error() << '\n';
      ok = false;
    } else {
      std::cerr << "database: " << a.db << '\n';
    }
  }
  if (!a.report.empty()) {
    if (auto w = write_report(r->experiments, a.report); !w) {
      std::cerr << "manobra bench: " << w.error() << '\n';
      ok = false;
    } else {
      std::cerr << "report: " << (fs::path(a.report) / "index.html").string() << '\n';
    }
  }
  if (!ok) return 1;
  if (r->interrupted) {
    std::cerr << fmt::format("manobra bench: interrupted after {} run(s)\n", r->runs);
    return 3;
  }
  return 0;
}

}  // namespace

Runner setup_bench(CLI::App& sub) {
  auto a = std::make_shared<BenchArgs>();
  sub.add_option("spec", a->spec, "bench spec (YAML or JSON; docs/bench.md)")->required();
  sub.add_option("--log", a->log,
                 "OMPL benchmark log (several problems: PATH's stem + .PROBLEM + extension)");
  sub.add_option("--db", a->db,
                 "SQLite database for Planner Arena (ompl_benchmark_statistics schema)");
  sub.add_option("--report", a->report, "directory for the report (index.html, SVG and PNG plots)");
  sub.add_option("--seed", a->seed, "override the spec's seed (1..4294967295)")
      ->check(CLI::Range(1u, 4294967295u));
  sub.add_option("--runs", a->runs, "override the spec's runs per planner")
      ->check(CLI::Range(1u, 100000u));
  return [a] { return run_bench_command(*a); };
}

}  // namespace manobra::cli
