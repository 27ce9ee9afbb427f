// The progress line of the commands that run many jobs (batch, bench): on a terminal one line
// redrawn in place — a bar, done/total, two counts, the ETA and a label — with the notable
// results printed above it; elsewhere (a log, CI) one plain line per finished job.
//
// Thread-safety: call from one thread (the commands call it from their progress callbacks).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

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

}  // namespace manobra::cli
