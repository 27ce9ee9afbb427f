// Stop requests (SIGINT, SIGTERM) as every subcommand honours them.
//
// StopFlag: for loops that poll (batch, bench): the handler only sets an atomic flag
// (async-signal-safe); the previous handlers come back when it is destroyed. One at a time.
// StopOnSignal: for a run that must be told (run: MissionRun::request_stop): SIGINT, SIGTERM,
// SIGHUP (the terminal went away) and a SIGPIPE sent to the process are blocked in every thread
// and taken by a watcher thread, so nothing unsafe runs in a handler; with `on_pause`, SIGUSR1
// (pause) and SIGUSR2 (resume) too.
#pragma once

#include <signal.h>

#include <atomic>
#include <functional>
#include <thread>

namespace manobra::cli {

class StopFlag {
 public:
  StopFlag();
  ~StopFlag();
  StopFlag(const StopFlag&) = delete;
  StopFlag& operator=(const StopFlag&) = delete;

  /// Set once SIGINT or SIGTERM arrived (the loops read it).
  const std::atomic<bool>& flag() const;
  bool requested() const { return flag().load(); }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

class StopOnSignal {
 public:
  /// `on_stop` runs on the watcher thread for each SIGINT, SIGTERM, SIGHUP or SIGPIPE.
  /// `on_pause(true)` for each SIGUSR1, `on_pause(false)` for each SIGUSR2, when given.
  explicit StopOnSignal(std::function<void()> on_stop,
                        std::function<void(bool)> on_pause = nullptr);
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  sigset_t set_{};
  sigset_t old_{};
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace manobra::cli
