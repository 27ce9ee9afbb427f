// The progress line of the commands that run many jobs (batch, bench): on a terminal one line
// redrawn in place — a bar, done/total, two counts, the ETA and a label — with the notable
// results printed above it; elsewhere (a log, CI) one plain line per finished job.
//
// Thread-safety: call from one thread (the commands call it from their progress callbacks).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <string>
#include <string_view>
#include <thread>

namespace manobra::cli {

class ProgressLine {
 public:
  /// `good` and `bad` name the two counts ("passed"/"failed", "solved"/"crashed").
  ProgressLine(std::string good, std::string bad);

  /// One finished job of `total`: `plain` is its line off a terminal; `notable`, when not
  /// empty, is printed above the bar on a terminal; `label` ends the bar.
  void advance(std::size_t done, std::size_t total, std::size_t good, std::size_t bad,
               std::string_view plain, std::string_view notable, std::string_view label = {});

  /// "m:ss".
  static std::string clock_text(double seconds);

 private:
  std::string good_, bad_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

/// On a terminal, a load that takes over a second (MANOBRA_NOTICE_AFTER seconds, 0 to 3600)
/// says what it is doing, and then how long it took; off a terminal (a log, a batch child) it
/// says nothing.
///
/// Thread-safety: construct and destroy on one thread; it waits on a thread of its own.
class LoadNotice {
 public:
  explicit LoadNotice(std::string what);
  LoadNotice(const LoadNotice&) = delete;
  LoadNotice& operator=(const LoadNotice&) = delete;
  ~LoadNotice();

  /// The delay before the notice shows: MANOBRA_NOTICE_AFTER when it is a number of seconds
  /// from 0 to 3600, else 1 s.
  static std::chrono::milliseconds delay();

 private:
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable_any wake_;
  bool shown_ = false;
  std::jthread waiter_;
};

}  // namespace manobra::cli
