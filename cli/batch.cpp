// manobra batch SPEC / manobra batch merge RESULTS…: options, progress and files; the work is
// in manobra_batch.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <thread>

#include "commands.h"
#include "interrupt.h"
#include "manobra/batch/report.h"
#include "manobra/batch/runner.h"
#include "manobra/batch/shard.h"
#include "manobra/batch/spec.h"
#include "manobra/support/files.h"
#include "manobra/support/text.h"
#include "output.h"
#include "progress.h"
#include "world_options.h"

namespace manobra::cli {

namespace {

namespace fs = std::filesystem;
using namespace manobra::batch;

struct BatchArgs {
  std::string spec;
  unsigned jobs = 0;
  std::string out = "batch-out";
  std::string junit;
  std::string json;
  std::optional<std::size_t> shard_index;
  std::optional<std::size_t> shard_count;
  bool keep = false;
  bool list = false;
  double grace = 2.0;
  std::size_t tail = 20;
  std::string runner;
  std::vector<std::string> merge_inputs;
  std::string cache;  ///< --cache DIR, given to every child with a map
  bool no_cache = false;
};

bool write_file(const std::string& path, const std::string& text) {
  return write_output(path, text, "manobra batch", Directories::Create);
}

bool write_outputs(const BatchArgs& a, const Results& r) {
  bool ok = true;
  if (!a.json.empty()) ok = write_file(a.json, to_json(r)) && ok;
  if (!a.junit.empty()) ok = write_file(a.junit, to_junit(r)) && ok;
  return ok;
}

/// The batch's progress: passed and failed counts, failures printed above the bar.
class ProgressView {
 public:
  explicit ProgressView(std::size_t total) : total_(total) {}
  void on(const JobResult& r, std::size_t done) {
    if (r.verdict == Verdict::Passed)
      ++passed_;
    else
      ++failed_;
    // A run that could not be judged says why in the child's own words, on the same line.
    std::string first = r.failures.empty() ? "" : r.failures.front();
    if (r.verdict == Verdict::Error)
      for (std::size_t i = 1; i < r.failures.size(); ++i) first += " | " + r.failures[i];
    const std::string plain =
        fmt::format("{} {} seed={} ({:.2f} s){}", verdict_name(r.verdict), r.job.case_name,
                    r.job.seed, r.wall_time, first.empty() ? "" : ": " + first);
    const std::string notable = r.verdict == Verdict::Passed
                                    ? std::string()
                                    : fmt::format("{} {} seed={}: {}", verdict_name(r.verdict),
                                                  r.job.case_name, r.job.seed, first);
    line_.advance(done, total_, passed_, failed_, plain, notable);
  }

 private:
  std::size_t total_, passed_ = 0, failed_ = 0;
  ProgressLine line_{"passed", "failed"};
};

/// --json and --junit are neither an input nor one file.
bool results_apart(const BatchArgs& a, const std::vector<NamedPath>& inputs) {
  std::vector<NamedPath> outputs;
  if (!a.json.empty()) outputs.push_back({"--json", a.json});
  if (!a.junit.empty()) outputs.push_back({"--junit", a.junit});
  return outputs_apart(inputs, outputs, "manobra batch");
}

int run_batch(const BatchArgs& a) {
  if (a.spec.empty()) {
    std::cerr << "manobra batch: a SPEC file is required (or `batch merge RESULTS…`)\n";
    return 2;
  }
  std::vector<NamedPath> inputs;
  inputs.push_back({"the spec", a.spec});
  if (!results_apart(a, inputs)) return 2;
  const auto spec = load_spec(a.spec);
  if (!spec) {
    for (const auto& e : spec.error()) std::cerr << format_error(e) << '\n';
    std::cerr << fmt::format("manobra batch: {} has {} error(s); nothing ran\n", a.spec,
                             spec.error().size());
    return 2;
  }
  const auto shard = resolve_shard(a.shard_index, a.shard_count, support::process_environment());
  if (!shard) {
    std::cerr << "manobra batch: " << shard.error() << '\n';
    return 2;
  }
  const auto every = all_jobs(*spec);
  const auto mine = select_shard(every, *shard);
  if (a.list) {
    for (const auto& j : mine) std::cout << fmt::format("{} seed={}\n", j.case_name, j.seed);
    return 0;
  }
  RunnerOptions o;
  o.executable = a.runner.empty() ? fs::read_symlink("/proc/self/exe").string() : a.runner;
  o.workers = a.jobs ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  o.out_dir = a.out;
  o.grace = a.grace;
  o.keep_all = a.keep;
  o.tail_lines = a.tail;
  if (a.no_cache) o.map_args = {"--no-cache"};
  if (!a.cache.empty()) o.map_args = {"--cache", fs::absolute(a.cache).string()};
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) {
    std::cerr << "manobra batch: cannot create " << a.out << ": " << ec.message() << '\n';
    return 2;
  }
  std::cerr << fmt::format("{}: {} job(s){} with {} worker(s)\n", a.spec, mine.size(),
                           shard->count > 1 ? fmt::format(" (shard {} of {}, from {})",
                                                          shard->index, shard->count, shard->source)
                                            : "",
                           o.workers);
  StopFlag stop;
  ProgressView view(mine.size());
  const auto t0 = std::chrono::steady_clock::now();
  Results r;
  r.spec = a.spec;
  r.spec_hash = support::hex64(spec->hash);
  for (const auto& c : spec->cases) r.cases.push_back(c.name);
  r.total_jobs = every.size();
  r.shard = *shard;
  r.jobs = run_jobs(
      *spec, mine, o, [&](const JobResult& j, std::size_t done) { view.on(j, done); },
      &stop.flag());
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << summary_table(r);
  std::cout << fmt::format("wall time: {:.3f} s; failing traces under {}\n", r.wall_time, a.out);
  if (!write_outputs(a, r)) return 2;
  if (stop.requested()) {
    std::cerr << fmt::format("manobra batch: interrupted after {} of {} job(s)\n", r.jobs.size(),
                             mine.size());
    return 3;
  }
  return totals(r.jobs).all_passed() ? 0 : 1;
}

int run_merge(const BatchArgs& a) {
  std::vector<NamedPath> inputs;
  for (const auto& path : a.merge_inputs) inputs.push_back({"the results", path});
  if (!results_apart(a, inputs)) return 2;
  std::vector<Results> shards;
  for (const auto& path : a.merge_inputs) {
    const auto text = support::read_file(path);
    if (!text) {
      std::cerr << "manobra batch merge: " << support::format_file_error(text.error()) << '\n';
      return 2;
    }
    auto r = results_from_json(*text);
    if (!r) {
      std::cerr << "manobra batch merge: " << path << ": " << r.error() << '\n';
      return 2;
    }
    shards.push_back(std::move(*r));
  }
  const auto merged = merge(shards);
  if (!merged) {
    std::cerr << "manobra batch merge: " << merged.error() << '\n';
    return 2;
  }
  std::cout << summary_table(*merged);
  if (!write_outputs(a, *merged)) return 2;
  return totals(merged->jobs).all_passed() ? 0 : 1;
}

}  // namespace

Runner setup_batch(CLI::App& app) {
  auto a = std::make_shared<BatchArgs>();
  auto* sub = &app;
  sub->add_option("SPEC", a->spec, "batch spec (YAML or JSON)");
  sub->add_option("-j,--jobs", a->jobs, "children at once (default: the number of cores)")
      ->check(CLI::Range(1u, 4096u));
  sub->add_option("--out", a->out, "traces and outputs of failing jobs go here")
      ->capture_default_str()
      ->type_name("DIR");
  sub->add_option("--junit", a->junit, "write JUnit XML to PATH")->type_name("PATH");
  sub->add_option("--json", a->json, "write the JSON results to PATH")->type_name("PATH");
  sub->add_option("--shard-index", a->shard_index, "this shard (default from the environment)");
  sub->add_option("--shard-count", a->shard_count, "number of shards")->check(CLI::PositiveNumber);
  sub->add_flag("--keep-all,--keep-traces", a->keep,
                "keep the files of passing jobs too (trace, output, flown path, picture)");
  sub->add_flag("--list", a->list, "list this shard's jobs and exit");
  add_cache_options(*sub, a->cache, a->no_cache);
  sub->add_option("--grace", a->grace, "seconds between SIGTERM and SIGKILL at the wall limit")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--tail", a->tail, "trace and output lines kept per job")->capture_default_str();
  sub->add_option("--runner", a->runner)->group("");  // another executable in place of manobra
  auto* merge = sub->add_subcommand("merge", "merge shard JSON results into one JUnit/JSON");
  merge->add_option("RESULTS", a->merge_inputs, "shard results (--json of each shard)")
      ->required()
      ->check(CLI::ExistingFile);
  merge->add_option("--junit", a->junit, "write JUnit XML to PATH")->type_name("PATH");
  merge->add_option("--json", a->json, "write the merged JSON results to PATH")->type_name("PATH");
  return [a, merge] { return merge->parsed() ? run_merge(*a) : run_batch(*a); };
}

}  // namespace manobra::cli
