#include "runs.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "manobra/support/files.h"
#include "manobra/support/process.h"

namespace manobra::service::detail {

namespace fs = std::filesystem;

namespace {

/// The last `bytes` of a file (all of it when shorter).
std::string tail_of(const fs::path& file, std::size_t bytes) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return {};
  const auto size = static_cast<std::size_t>(in.tellg());
  const std::size_t from = size > bytes ? size - bytes : 0;
  in.seekg(static_cast<std::streamoff>(from));
  std::string text(size - from, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return text;
}

/// The trace's mission_end result, or empty when its last line is not one.
std::string result_of(const fs::path& trace) {
  std::string tail = tail_of(trace, 64 << 10);
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  const auto line = tail.substr(tail.rfind('\n') + 1);
  const auto j = nlohmann::json::parse(line, nullptr, false);
  if (!j.is_object() || j.value("event", "") != "mission_end") return {};
  return j.value("result", "");
}

bool mentions_oom(std::string_view text) {
  return text.find("bad_alloc") != std::string_view::npos ||
         text.find("Cannot allocate memory") != std::string_view::npos ||
         text.find("out of memory") != std::string_view::npos;
}

/// The last few lines the child printed, for the detail of a run that did not complete.
std::string last_lines(const std::string& output, std::size_t n) {
  std::string text = output;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  std::size_t from = text.size();
  for (std::size_t i = 0; i < n && from != std::string::npos && from > 0; ++i)
    from = text.rfind('\n', from - 1);
  return from == std::string::npos ? text : text.substr(from + 1);
}

struct Ending {
  std::string state, detail;
};

/// How a child that ended with `status` ended the run.
Ending judge(int status, bool abort, bool over, double wall_limit, std::uint64_t memory_mib,
             const std::string& output) {
  const bool oom = memory_mib > 0 && mentions_oom(output);
  if (over) return {"timeout", fmt::format("wall limit of {} s exceeded", wall_limit)};
  if (WIFSIGNALED(status)) {
    const std::string sig = support::signal_name(WTERMSIG(status));
    if (abort) return {"aborted", "killed by " + sig + " after the grace"};
    if (oom) return {"out_of_memory", fmt::format("out of memory (limit {} MiB)", memory_mib)};
    return {"crashed", fmt::format("crashed: {} ({})", sig, ::strsignal(WTERMSIG(status)))};
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // manobra run: 0 completed, 1 load errors or failed, 3 aborted, 4 timeout, 5 completed with
  // failures.
  if (code == 0 || code == 5) return {"completed", ""};
  if (code == 3) return {"aborted", abort ? "" : last_lines(output, 3)};
  if (code == 4) return {"timeout", "the mission's time limit (until) was reached"};
  if (oom) return {"out_of_memory", fmt::format("out of memory (limit {} MiB)", memory_mib)};
  return {"failed", fmt::format("manobra run exited {}: {}", code, last_lines(output, 5))};
}

}  // namespace

Runs::Runs(Store& store, fs::path dir, std::string executable, RunLimits limits)
    : store_(store), dir_(std::move(dir)), executable_(std::move(executable)), limits_(limits) {
  thread_ = std::thread([this] { supervise(); });
}

Runs::~Runs() {
  stop_all();
}

fs::path Runs::run_dir(std::int64_t id) const {
  return dir_ / "runs" / std::to_string(id);
}

fs::path Runs::trace_path(std::int64_t id) const {
  return run_dir(id) / "trace.jsonl";
}

tl::expected<std::int64_t, ApiError> Runs::submit(const std::string& request,
                                                  const std::string& mission,
                                                  const std::string& map, ChildPlan plan) {
  std::lock_guard lock(mutex_);
  if (stopping_) return tl::unexpected(ApiError{503, "stopping", "the service is stopping"});
  if (active_.size() >= limits_.max_runs)
    return tl::unexpected(ApiError{429, "too many runs",
                                   fmt::format("{} runs are active (--max-runs)", active_.size())});
  const auto id = store_.insert(request, mission, map, plan.speed);
  if (!id) return tl::unexpected(ApiError{500, "store", id.error()});
  std::error_code ec;
  fs::create_directories(run_dir(*id), ec);
  if (plan.mission_text) {
    plan.cwd = run_dir(*id);
    plan.mission = "mission.mis";
    plan.args.insert(plan.args.end(), {"--root", plan.cwd.string()});
    if (auto w = support::write_file_atomic(plan.cwd / plan.mission, *plan.mission_text); !w)
      ec = std::make_error_code(std::errc::io_error);
  }
  if (ec) {
    store_.set_finished(*id, "failed", "", "cannot prepare the run's directory", -1);
    return tl::unexpected(ApiError{500, "store", "cannot prepare the run's directory"});
  }
  store_.set_trace(*id, fs::relative(trace_path(*id), dir_).generic_string());
  Active a;
  a.id = *id;
  a.plan = std::move(plan);
  active_.emplace(*id, std::move(a));
  wake_.notify_all();
  return *id;
}

AbortOutcome Runs::abort(std::int64_t id) {
  {
    std::lock_guard lock(mutex_);
    if (const auto it = active_.find(id); it != active_.end()) {
      it->second.abort = true;
      wake_.notify_all();
      return AbortOutcome::Requested;
    }
  }
  return store_.get(id) ? AbortOutcome::Ended : AbortOutcome::NotFound;
}

std::optional<ApiError> Runs::pause(std::int64_t id, bool pause) {
  std::lock_guard lock(mutex_);
  const auto it = active_.find(id);
  if (it == active_.end()) {
    if (store_.get(id)) return ApiError{409, "run ended", "the run has already ended"};
    return ApiError{404, "not found", "no run " + std::to_string(id)};
  }
  Active& a = it->second;
  if (!a.plan.no_pause.empty()) return ApiError{409, "cannot pause", a.plan.no_pause};
  if (a.pid < 0) return ApiError{409, "not started", "the run has not started yet"};
  if (a.term) return ApiError{409, "ending", "the run is ending"};
  if (a.paused == pause)
    return ApiError{409, pause ? "paused" : "not paused",
                    pause ? "the run is paused already" : "the run is not paused"};
  // The child's watcher thread takes the signal (manobra run: SIGUSR1 pauses, SIGUSR2 resumes).
  if (::kill(a.pid, pause ? SIGUSR1 : SIGUSR2) != 0)
    return ApiError{409, "run ended", "the run has already ended"};
  a.paused = pause;
  store_.set_state(id, pause ? "paused" : "running");
  return std::nullopt;
}

bool Runs::active(std::int64_t id) {
  std::lock_guard lock(mutex_);
  return active_.count(id) != 0;
}

std::size_t Runs::active_count() {
  std::lock_guard lock(mutex_);
  return active_.size();
}

void Runs::start(Active& a) {
  const fs::path dir = run_dir(a.id);
  std::vector<std::string> args{executable_, "run", a.plan.mission};
  args.insert(args.end(), a.plan.args.begin(), a.plan.args.end());
  args.insert(args.end(),
              {"--trace", trace_path(a.id).string(), "--log", (dir / "load.log").string(), "-q"});
  if (std::find(args.begin(), args.end(), "--map") != args.end()) {  // the picture in both kinds
    const fs::path trace = trace_path(a.id);
    args.insert(args.end(), {"--picture", fs::path(trace).replace_extension(".png").string(),
                             "--picture", fs::path(trace).replace_extension(".svg").string()});
  }
  support::SpawnOptions o{args, dir / "output.txt", limits_.memory_mib, a.plan.cwd, true, true};
  a.pid = support::spawn(o);
  a.started = Clock::now();
  if (a.pid > 0) store_.set_running(a.id);
}

bool Runs::reap(Active& a, Clock::time_point now) {
  int status = 0;
  const pid_t got = ::waitpid(a.pid, &status, WNOHANG);
  if (got != a.pid && !(got < 0 && errno == ECHILD)) {
    const bool over = now - a.started > std::chrono::duration<double>(limits_.wall_limit);
    if (!a.term && (over || a.abort || stopping_)) {
      a.over = over;
      a.abort = a.abort || !over;
      a.term = true;
      a.term_sent = now;
      ::kill(-a.pid, SIGTERM);
    } else if (a.term && !a.killed &&
               now - a.term_sent > std::chrono::duration<double>(limits_.grace)) {
      a.killed = true;
      ::kill(-a.pid, SIGKILL);
    }
    return false;
  }
  ::kill(-a.pid, SIGKILL);  // whatever it started and left behind
  const std::string output = tail_of(run_dir(a.id) / "output.txt", 4096);
  const Ending e = judge(status, a.abort, a.over, limits_.wall_limit, limits_.memory_mib, output);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  store_.set_finished(a.id, e.state, result_of(trace_path(a.id)), e.detail, code);
  return true;
}

void Runs::supervise() {
  std::unique_lock lock(mutex_);
  for (;;) {
    const auto now = Clock::now();
    for (auto it = active_.begin(); it != active_.end();) {
      Active& a = it->second;
      if (a.pid < 0 && (a.abort || stopping_)) {
        store_.set_finished(a.id, "aborted", "", "aborted before it started", -1);
        it = active_.erase(it);
        continue;
      }
      if (a.pid < 0) {
        start(a);
        if (a.pid < 0) {
          store_.set_finished(a.id, "failed", "",
                              fmt::format("cannot start {}: {}", executable_, std::strerror(errno)),
                              -1);
          it = active_.erase(it);
          continue;
        }
      }
      if (reap(a, now)) {
        it = active_.erase(it);
        continue;
      }
      ++it;
    }
    if (stopping_ && active_.empty()) break;
    wake_.wait_for(lock, std::chrono::milliseconds(2));
  }
  stopped_ = true;
  wake_.notify_all();
}

void Runs::stop_all() {
  std::unique_lock lock(mutex_);
  stopping_ = true;
  wake_.notify_all();
  lock.unlock();
  if (thread_.joinable()) thread_.join();
}

}  // namespace manobra::service::detail
