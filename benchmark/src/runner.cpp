// The parent side: prepare every problem, then one child per planner run (fork), each under a
// memory limit (RLIMIT_AS: its size at fork plus the spec's limit) and a wall limit (OMPL's own
// 1.25 × time limit plus a grace, then SIGKILL). Results go into OMPL's experiment layout.
#include <fcntl.h>
#include <fmt/format.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>

#include "internal.h"
#include "manobra/support/process.h"

namespace manobra::benchmark {

namespace ob = ompl::base;
using Clock = std::chrono::steady_clock;

std::string_view run_outcome_name(RunOutcome o) {
  switch (o) {
    case RunOutcome::Completed:
      return "completed";
    case RunOutcome::Crashed:
      return "crashed";
    case RunOutcome::OutOfMemory:
      return "out_of_memory";
    case RunOutcome::WallLimit:
      return "wall_limit";
  }
  return "unknown";
}

namespace {

std::uint64_t address_space_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long long pages = 0;
  if (f != nullptr) {
    if (std::fscanf(f, "%llu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

struct ChildResult {
  RunOutcome outcome = RunOutcome::Completed;
  std::string output;  ///< JSON from the child
  std::string err;     ///< the tail of its stderr
  std::string crash;   ///< how it ended, when not Completed
  double seconds = 0;
};

bool mentions_oom(const std::string& text) {
  return text.find("bad_alloc") != std::string::npos ||
         text.find("Cannot allocate memory") != std::string::npos ||
         text.find("out of memory") != std::string::npos;
}

/// The last non-empty line the child wrote to stderr (what std::terminate says), at most 200
/// characters.
std::string last_error_line(const std::string& err) {
  const std::size_t end = err.find_last_not_of("\n ");
  if (end == std::string::npos) return {};
  const std::size_t nl = err.rfind('\n', end);
  const std::size_t begin = nl == std::string::npos ? 0 : nl + 1;
  std::string line = err.substr(begin, end - begin + 1);
  if (line.size() > 200) line.resize(200);
  return line;
}

/// Forks one run, reads its result and stderr until both close or the wall limit passes.
ChildResult run_in_child(const Spec& spec, const detail::Prepared& p,
                         const detail::PlannerSource& src, const PlannerConfig& c,
                         std::uint32_t seed, double grace) {
  ChildResult r;
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) {
    r.outcome = RunOutcome::Crashed;
    r.crash = std::string("cannot create a pipe: ") + std::strerror(errno);
    return r;
  }
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    r.outcome = RunOutcome::Crashed;
    r.crash = std::string("cannot create a pipe: ") + std::strerror(errno);
    return r;
  }
  const std::uint64_t limit =
      address_space_bytes() + static_cast<std::uint64_t>(spec.memory_limit_mib * 1024 * 1024);
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(out[0]);
    ::close(err[0]);
    ::dup2(err[1], 2);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, 0);
      ::dup2(null, 1);
    }
    support::set_address_space_limit(limit);
    detail::run_child(spec, p, src, c, seed, out[1]);
  }
  ::close(out[1]);
  ::close(err[1]);
  if (pid < 0) {
    ::close(out[0]);
    ::close(err[0]);
    r.outcome = RunOutcome::Crashed;
    r.crash = std::string("cannot fork: ") + std::strerror(errno);
    return r;
  }
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(spec.time_limit * 1.25 + grace));
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  bool killed = false;
  char buf[65536];
  while (fds[0].fd >= 0 || fds[1].fd >= 0) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      ::kill(pid, SIGKILL);
      killed = true;
      break;
    }
    const int n = ::poll(fds, 2, static_cast<int>(left.count()) + 1);
    if (n < 0 && errno == EINTR) continue;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const auto got = ::read(fds[i].fd, buf, sizeof buf);
      if (got <= 0) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        continue;
      }
      std::string& into = i == 0 ? r.output : r.err;
      into.append(buf, static_cast<std::size_t>(got));
      if (i == 1 && into.size() > 8192) into.erase(0, into.size() - 4096);
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) ::close(f.fd);
  const int status = support::reap(pid);
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const bool oom = mentions_oom(r.err);
  if (killed) {
    r.outcome = RunOutcome::WallLimit;
    r.crash = fmt::format("wall limit {:g} s exceeded; killed", spec.time_limit * 1.25 + grace);
  } else if (WIFSIGNALED(status)) {
    r.outcome = oom ? RunOutcome::OutOfMemory : RunOutcome::Crashed;
    r.crash =
        fmt::format("{}{}", support::signal_name(WTERMSIG(status)),
                    oom ? fmt::format(" (out of memory, limit {:g} MiB)", spec.memory_limit_mib)
                        : std::string());
    const std::string line = last_error_line(r.err);
    if (!line.empty()) r.crash += ": " + line;
  } else if (WEXITSTATUS(status) != 0) {
    std::string why;
    try {
      const auto j = nlohmann::json::parse(r.output);
      if (j.contains("error")) why = j["error"].get<std::string>();
    } catch (const std::exception&) {
    }
    const bool oom_exit = oom || mentions_oom(why);
    r.outcome = oom_exit ? RunOutcome::OutOfMemory : RunOutcome::Crashed;
    r.crash = "exit " + std::to_string(WEXITSTATUS(status));
    if (!why.empty()) r.crash += ": " + why;
    if (oom_exit) r.crash += fmt::format(" (out of memory, limit {:g} MiB)", spec.memory_limit_mib);
  }
  return r;
}

}  // namespace

namespace detail {
/// Fills one run of `pr` from a child's result; true when it solved.
bool record_run(const ChildResult& cr, const Properties& extra, PlannerResults& pr,
                BenchResults& totals);
}  // namespace detail

tl::expected<BenchResults, support::LocatedErrors> run_bench(const Spec& spec,
                                                             const BenchOptions& options) {
  support::LocatedErrors errors;
  auto src = detail::PlannerSource::open(spec.plugins);
  if (!src) return tl::unexpected(support::LocatedErrors{{spec.file, 0, 0, src.error()}});
  // OMPL's messages (settings applied, seeds) are not printed: libraries never print.
  struct Quiet {
    ompl::msg::OutputHandler* previous = ompl::msg::getOutputHandler();
    Quiet() { ompl::msg::noOutputHandler(); }
    ~Quiet() {
      if (previous != nullptr) ompl::msg::useOutputHandler(previous);
    }
  } quiet;
  BenchResults results;
  std::vector<detail::Prepared> prepared;
  std::vector<std::vector<Properties>> commons;
  for (const Problem& problem : spec.problems) {
    std::error_code ec;
    if (problem.if_present && !std::filesystem::is_regular_file(problem.map, ec)) {
      results.skipped.push_back(problem.name + ": " + problem.map + " is not present");
      continue;
    }
    auto p = detail::prepare(spec, problem, options.cache, results.warnings);
    if (!p) {
      errors.insert(errors.end(), p.error().begin(), p.error().end());
      continue;
    }
    std::vector<Properties> common(spec.planners.size());
    for (std::size_t i = 0; i < spec.planners.size(); ++i) {
      auto e = detail::check_planner(spec, *p, *src, spec.planners[i], common[i]);
      errors.insert(errors.end(), e.begin(), e.end());
    }
    prepared.push_back(std::move(*p));
    commons.push_back(std::move(common));
  }
  if (!errors.empty()) return tl::unexpected(errors);

  const std::string cpu_info = prepared.empty() ? std::string() : ompl::machine::getCPUInfo();
  RunEvent ev;
  // A run's place in the spec's full list (problems, skipped ones included, then planners, then
  // run indices) decides its shard.
  const auto place = [&](const detail::Prepared& p, std::size_t planner, unsigned run) {
    const auto problem = static_cast<std::size_t>(p.problem - spec.problems.data());
    return (problem * spec.planners.size() + planner) * spec.runs + run;
  };
  for (const auto& p : prepared)
    for (std::size_t i = 0; i < spec.planners.size(); ++i)
      for (unsigned run = 0; run < spec.runs; ++run)
        if (support::in_shard(place(p, i, run), options.shard)) ++ev.total;
  for (std::size_t k = 0; k < prepared.size() && !results.interrupted; ++k) {
    const detail::Prepared& p = prepared[k];
    Experiment e;
    e.problem = p.problem->name;
    e.name = spec.name + "." + p.problem->name;
    e.max_time = spec.time_limit;
    e.max_mem = spec.memory_limit_mib;
    e.run_count = spec.runs;
    e.seed = spec.seed;
    e.parameters = detail::experiment_parameters(spec, p);
    e.start = std::chrono::system_clock::now();
    const auto t0 = Clock::now();
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    e.host = host;
    e.cpu_info = cpu_info;
    for (std::size_t i = 0; i < spec.planners.size() && !results.interrupted; ++i) {
      const PlannerConfig& c = spec.planners[i];
      PlannerResults pr;
      pr.name = "geometric_" + c.name;
      pr.common = commons[k][i];
      for (unsigned run = 0; run < spec.runs; ++run) {
        if (!support::in_shard(place(p, i, run), options.shard)) continue;
        if (options.stop && options.stop->load()) {
          results.interrupted = true;
          break;
        }
        const std::uint32_t seed = run_seed(spec.seed, seed_name(*p.problem), c.name, run);
        const ChildResult cr = run_in_child(spec, p, *src, c, seed, options.grace);
        if (cr.outcome == RunOutcome::Completed && e.setup_info.empty()) {
          try {
            const auto j = nlohmann::json::parse(cr.output);
            e.setup_info = j.value("setup", "");
          } catch (const std::exception&) {
          }
        }
        Properties extra{{"map STRING", std::filesystem::path(p.problem->map).filename().string()},
                         {"action STRING", p.problem->action},
                         {"seed INTEGER", std::to_string(seed)}};
        ev.solved = detail::record_run(cr, extra, pr, results);
        pr.runs.back()["run index INTEGER"] = std::to_string(run);
        ev.done++;
        ev.problem = p.problem->name;
        ev.planner = c.name;
        ev.run = run;
        ev.outcome = cr.outcome;
        ev.seconds = cr.seconds;
        if (options.progress) options.progress(ev);
      }
      e.planners.push_back(std::move(pr));
    }
    e.total_duration = std::chrono::duration<double>(Clock::now() - t0).count();
    results.experiments.push_back(std::move(e));
  }
  return results;
}

namespace detail {

bool record_run(const ChildResult& cr, const Properties& extra, PlannerResults& pr,
                BenchResults& totals) {
  totals.runs++;
  Properties run;
  std::vector<Properties> progress;
  bool ok = cr.outcome == RunOutcome::Completed;
  if (ok) {
    try {
      const auto j = nlohmann::json::parse(cr.output);
      run = j.at("run").get<Properties>();
      progress = j.at("progress").get<std::vector<Properties>>();
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) {
    totals.crashed++;
    run = extra;
    run["time REAL"] = fmt::format("{:g}", cr.seconds);
    run["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::CRASH));
    run["solved BOOLEAN"] = "0";
    std::string how = cr.crash.empty() ? "no result from the run" : cr.crash;
    for (char& ch : how)
      if (ch == ';' || ch == '\n') ch = ',';
    run["crash STRING"] = how;
  } else {
    double used = 0;
    try {
      used = std::stod(run.at("time REAL"));
      if (auto it = run.find("simplification time REAL"); it != run.end())
        used += std::stod(it->second);
    } catch (const std::exception&) {
    }
    totals.overhead_seconds += std::max(0.0, cr.seconds - used);
  }
  pr.runs.push_back(std::move(run));
  pr.progress.push_back(std::move(progress));
  const auto s = pr.runs.back().find("solved BOOLEAN");
  return s != pr.runs.back().end() && s->second == "1";
}

}  // namespace detail
}  // namespace manobra::benchmark
