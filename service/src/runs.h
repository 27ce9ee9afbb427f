// The runs: each a `manobra run` child started, watched and ended by one supervisor thread
// (docs/service.md, "Runs"). The children are started by that thread only, so that they die
// with it (PR_SET_PDEATHSIG) when the service is killed.
//
// Thread-safety: every member may be called from any thread.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <tl/expected.hpp>
#include <vector>

#include "body.h"
#include "store.h"

namespace manobra::service::detail {

struct RunLimits {
  unsigned max_runs = 4;
  double wall_limit = 3600;
  std::uint64_t memory_mib = 4096;
  double grace = 2.0;
};

/// What one child is told: `EXE run MISSION ARGS… --trace T --log L -q`, run in `cwd`; with
/// `mission_text` the mission is that text, written as mission.mis in the run's directory (its
/// cwd and root).
struct ChildPlan {
  std::string mission;  ///< the mission argument (relative to cwd)
  std::filesystem::path cwd;
  std::vector<std::string> args;
  std::optional<std::string> mission_text;
  /// Why the run cannot pause (a simulated clock, a vehicle that cannot hover); empty: it can.
  std::string no_pause;
  /// A real-time run's speed (stored with the run; its --speed is in args); none: simulated.
  std::optional<double> speed;
};

enum class AbortOutcome { Requested, NotFound, Ended };

class Runs {
 public:
  Runs(Store& store, std::filesystem::path dir, std::string executable, RunLimits limits);
  ~Runs();  ///< stops every run (as stop_all) and the supervisor
  Runs(const Runs&) = delete;
  Runs& operator=(const Runs&) = delete;

  /// A new run, queued for the supervisor: its id; 429 when max_runs are active already.
  tl::expected<std::int64_t, ApiError> submit(const std::string& request,
                                              const std::string& mission, const std::string& map,
                                              ChildPlan plan);
  AbortOutcome abort(std::int64_t id);
  /// Pauses (SIGUSR1) or resumes (SIGUSR2) a running real-time run; the state becomes paused or
  /// running. 404 unknown, 409 when it cannot (ended, not started, simulated, already so).
  std::optional<ApiError> pause(std::int64_t id, bool pause);
  /// Queued or running (its trace may still grow).
  bool active(std::int64_t id);
  std::size_t active_count();
  /// The trace of run `id` (it need not exist yet).
  std::filesystem::path trace_path(std::int64_t id) const;
  /// Aborts every active run (SIGTERM, SIGKILL after the grace) and waits until each has ended
  /// and is stored. No run is started afterwards.
  void stop_all();

 private:
  using Clock = std::chrono::steady_clock;
  struct Active {
    std::int64_t id = 0;
    ChildPlan plan;
    pid_t pid = -1;
    Clock::time_point started, term_sent;
    bool abort = false, over = false, term = false, killed = false, paused = false;
  };
  void supervise();
  void start(Active& a);
  /// Reaps `a` if it has ended: true when it has (and is stored).
  bool reap(Active& a, Clock::time_point now);
  std::filesystem::path run_dir(std::int64_t id) const;

  Store& store_;
  std::filesystem::path dir_;
  std::string executable_;
  RunLimits limits_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::map<std::int64_t, Active> active_;
  bool stopping_ = false;
  bool stopped_ = false;
  std::thread thread_;
};

}  // namespace manobra::service::detail
