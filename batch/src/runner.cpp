// Child processes: fork/exec of `manobra run`, limits, reaping, judging.
#include "manobra/batch/runner.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>

#include "file_lines.h"
#include "manobra/batch/verdict.h"
#include "manobra/support/files.h"
#include "manobra/support/process.h"
#include "manobra/support/text.h"

namespace manobra::batch {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

bool mentions_oom(std::string_view text) {
  return text.find("bad_alloc") != std::string_view::npos ||
         text.find("Cannot allocate memory") != std::string_view::npos ||
         text.find("out of memory") != std::string_view::npos;
}

/// The shortest text that reads back the same double: the child runs with the spec's values
/// exactly ({:g} kept six digits: a time limit of 1234567.25 s became 1.23457e+06).
std::string seconds(double s) {
  return fmt::format("{}", s);
}

struct Running {
  std::size_t slot = 0;  ///< index into jobs
  pid_t pid = -1;
  Clock::time_point started;
  Clock::time_point term_sent;
  bool killed_for_time = false;
  bool term = false;
  bool killed = false;
};

struct Paths {
  fs::path trace, output, load_log;
};

Paths paths_of(const fs::path& out_dir, const Job& job) {
  const fs::path dir = out_dir / job.case_name;
  const std::string stem = fmt::format("seed-{}", job.seed);
  return {dir / (stem + ".jsonl"), dir / (stem + ".out"), dir / (stem + ".load.log")};
}

/// Every file a child writes beside its trace (`manobra run --trace T` puts the flown path and
/// the picture there): all kept for a run that did not pass, none for one that did.
std::vector<fs::path> files_of(const Paths& p) {
  return {p.trace,
          p.output,
          p.load_log,
          fs::path(p.trace).replace_extension(".flown.csv"),
          fs::path(p.trace).replace_extension(".flown.ply"),
          fs::path(p.trace).replace_extension(".png")};
}

}  // namespace

std::vector<std::string> child_arguments(const Case& c, std::uint64_t seed,
                                         const std::string& executable, const fs::path& trace,
                                         const fs::path& load_log,
                                         const std::vector<std::string>& map_args) {
  std::vector<std::string> a{executable,
                             "run",
                             c.mission,
                             "--seed",
                             std::to_string(seed),
                             "--until",
                             seconds(c.time_limit),
                             "--step",
                             seconds(c.step),
                             "--trace",
                             trace.string(),
                             "--log",
                             load_log.string(),
                             "-q"};
  if (!c.map.empty()) {
    a.insert(a.end(), {"--map", c.map});
    a.insert(a.end(), map_args.begin(), map_args.end());
  }
  if (!c.vehicle.empty()) a.insert(a.end(), {"--vehicle", c.vehicle});
  if (!c.start.empty()) a.insert(a.end(), {"--start", c.start});
  for (const auto& e : c.events) a.insert(a.end(), {"--event", e});
  for (const auto& p : c.plugins) a.insert(a.end(), {"--plugin", p});
  a.insert(a.end(), c.args.begin(), c.args.end());
  return a;
}

namespace {

/// A child's trace, read once as it is judged: its facts and the case's trace conditions.
struct TraceRead {
  detail::FileLines file;
  tl::expected<TraceFacts, std::string> facts;
};

TraceRead read_child_trace(const fs::path& path, const Expectations& expect,
                           std::size_t tail_lines) {
  TraceReader reader(expect);
  std::string error;
  TraceRead r;
  r.file = detail::read_lines(path, tail_lines, [&](std::string_view line, bool too_long) {
    const auto ok =
        too_long ? reader.add_too_long_line(detail::FileLines::kMaxLine) : reader.add_line(line);
    if (!ok && error.empty()) error = ok.error();
  });
  r.facts = error.empty() ? tl::expected<TraceFacts, std::string>(reader.take_facts())
                          : tl::unexpected(error);
  return r;
}

/// The child's own output: its tail, and whether it says it ran out of memory.
struct OutputRead {
  detail::FileLines file;
  bool mentions_oom = false;
};

OutputRead read_child_output(const fs::path& path, std::size_t tail_lines) {
  OutputRead r;
  r.file = detail::read_lines(
      path, std::max<std::size_t>(tail_lines, 3),
      [&](std::string_view line, bool) { r.mentions_oom = r.mentions_oom || mentions_oom(line); });
  return r;
}

std::vector<std::string> last(const std::vector<std::string>& lines, std::size_t n) {
  return {lines.end() - static_cast<std::ptrdiff_t>(std::min(n, lines.size())), lines.end()};
}

JobResult judge(const Case& c, const Job& job, int status, bool killed_for_time,
                const TraceRead& trace, const OutputRead& output, std::size_t tail_lines) {
  JobResult r;
  r.job = job;
  r.trace_tail = last(trace.file.tail, tail_lines);
  r.output_tail = last(output.file.tail, tail_lines);
  r.trace_hash = support::hex64(trace.file.hash);
  r.trace_bytes = trace.file.bytes;
  const auto& facts = trace.facts;
  if (facts) {
    r.result = facts->result;
    r.mission_time = facts->mission_time;
  }
  bool oom_in_trace = false;
  if (facts) {
    for (const auto& e : facts->errors) oom_in_trace = oom_in_trace || mentions_oom(e);
    oom_in_trace = oom_in_trace || mentions_oom(facts->last_error);
  }
  // Under an address-space limit too small to load the program the kernel kills the child
  // (SIGSEGV) before its main: nothing written, no trace.
  const bool starved = c.memory_limit_mib > 0 && WIFSIGNALED(status) && trace.file.bytes == 0 &&
                       output.file.bytes == 0;
  const bool oom = c.memory_limit_mib > 0 && (output.mentions_oom || oom_in_trace || starved);
  if (WIFSIGNALED(status)) r.signal = support::signal_name(WTERMSIG(status));
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);

  if (killed_for_time) {
    r.verdict = Verdict::TimedOut;
    r.failures.push_back(fmt::format("wall limit of {} s exceeded; stopped by {}",
                                     seconds(c.wall_limit),
                                     r.signal.empty() ? "SIGTERM" : r.signal));
    return r;
  }
  if (oom && (WIFSIGNALED(status) || r.exit_code != 0)) {
    r.verdict = Verdict::OutOfMemory;
    r.failures.push_back(
        fmt::format("out of memory (limit {} MiB){}{}", c.memory_limit_mib,
                    r.signal.empty() ? "" : "; killed by " + r.signal,
                    starved ? " before it started: the limit is too small to load manobra" : ""));
    return r;
  }
  if (WIFSIGNALED(status)) {
    r.verdict = Verdict::Crashed;
    r.failures.push_back(fmt::format("crashed: {} ({})", r.signal, ::strsignal(WTERMSIG(status))));
    return r;
  }
  // manobra run: 0 completed, 1 load errors or failed, 2 usage, 3 aborted, 4 timeout,
  // 5 completed with failures.
  const bool known = r.exit_code == 0 || r.exit_code == 1 || (r.exit_code >= 3 && r.exit_code <= 5);
  if (!known || !facts || !facts->ended) {
    r.verdict = Verdict::Error;
    std::string why = !facts ? facts.error() : "the trace has no mission_end";
    r.failures.push_back(fmt::format("manobra run exited {} ({})", r.exit_code, why));
    for (const auto& line : last(output.file.tail, 3))
      if (!line.empty()) r.failures.push_back(line);
    return r;
  }
  r.failures = check(c.expect, *facts);
  r.verdict = r.failures.empty() ? Verdict::Passed : Verdict::Failed;
  return r;
}

}  // namespace

std::vector<JobResult> run_jobs(const Spec& spec, const std::vector<Job>& jobs,
                                const RunnerOptions& o, const Progress& progress,
                                const std::atomic<bool>* stop) {
  std::vector<std::optional<JobResult>> results(jobs.size());
  std::vector<Running> running;
  std::size_t next = 0, done = 0;
  const unsigned workers = o.workers == 0 ? 1 : o.workers;
  const auto grace = std::chrono::duration<double>(o.grace);

  const auto finish = [&](std::size_t slot, JobResult r) {
    const Paths p = paths_of(o.out_dir, jobs[slot]);
    std::error_code ec;
    if (r.verdict == Verdict::Passed && !o.keep_all) {
      for (const auto& f : files_of(p)) fs::remove(f, ec);
    } else {
      r.trace_file = fs::relative(p.trace, o.out_dir, ec).generic_string();
    }
    results[slot] = std::move(r);
    ++done;
    if (progress) progress(*results[slot], done);
  };

  while (next < jobs.size() || !running.empty()) {
    const bool stopping = stop && stop->load();
    while (!stopping && next < jobs.size() && running.size() < workers) {
      const std::size_t slot = next++;
      const Job& job = jobs[slot];
      const Case& c = spec.cases.at(job.case_index);
      const Paths p = paths_of(o.out_dir, job);
      std::error_code ec;
      fs::create_directories(p.trace.parent_path(), ec);
      for (const auto& f : files_of(p)) fs::remove(f, ec);  // none left from an earlier batch
      const auto args = child_arguments(c, job.seed, o.executable, p.trace, p.load_log, o.map_args);
      const pid_t pid = support::spawn({args, p.output, c.memory_limit_mib, {}, false, false});
      if (pid < 0) {
        JobResult r;
        r.job = job;
        r.verdict = Verdict::Error;
        r.failures.push_back(
            fmt::format("cannot start {}: {}", o.executable, std::strerror(errno)));
        finish(slot, std::move(r));
        continue;
      }
      running.push_back({slot, pid, Clock::now(), {}, false, false, false});
    }
    const auto now = Clock::now();
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t got = ::waitpid(it->pid, &status, WNOHANG);
      if (got == it->pid || (got < 0 && errno == ECHILD)) {
        if (got < 0) status = 0;
        const double wall = std::chrono::duration<double>(now - it->started).count();
        if (it->killed_for_time || WIFSIGNALED(status)) ::kill(-it->pid, SIGKILL);  // leftovers
        const Job& job = jobs[it->slot];
        const Paths p = paths_of(o.out_dir, job);
        const Case& c = spec.cases.at(job.case_index);
        JobResult r = judge(c, job, status, it->killed_for_time,
                            read_child_trace(p.trace, c.expect, o.tail_lines),
                            read_child_output(p.output, o.tail_lines), o.tail_lines);
        r.wall_time = wall;
        const std::size_t slot = it->slot;
        it = running.erase(it);
        finish(slot, std::move(r));
        continue;
      }
      const Case& c = spec.cases.at(jobs[it->slot].case_index);
      const bool over = now - it->started > std::chrono::duration<double>(c.wall_limit);
      if (!it->term && (over || stopping)) {
        it->killed_for_time = over;
        it->term = true;
        it->term_sent = now;
        ::kill(-it->pid, SIGTERM);
      } else if (it->term && !it->killed && now - it->term_sent > grace) {
        it->killed = true;
        ::kill(-it->pid, SIGKILL);
      }
      ++it;
    }
    if (stopping && running.empty()) break;
    if (!running.empty()) {
      const timespec tick{0, 1'000'000};
      ::nanosleep(&tick, nullptr);
    }
  }
  std::vector<JobResult> out;
  for (auto& r : results)
    if (r) out.push_back(std::move(*r));
  return out;
}

}  // namespace manobra::batch
