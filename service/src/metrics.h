// What GET /metrics reports beyond the store's counts (docs/service.md, "Metrics"): request
// latency as a histogram per route class, events streamed (in total and per second over the
// last seconds), the service's resident memory. The Prometheus text format.
//
// Thread-safety: every member may be called from any thread.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

namespace manobra::service::detail {

/// The class of a route, the histogram's label: `health`, `check`, `runs` (list, submit),
/// `run` (one run's state), `control` (abort, pause, resume), `files` (trace, pictures, graph),
/// `events` (streams, to their header), `maps`, `metrics`, `page`, `other`.
std::string_view route_class(std::string_view method, std::string_view path);

class Metrics {
 public:
  /// Upper bounds of the latency buckets, seconds (+Inf follows).
  static constexpr std::array<double, 14> kBounds = {
      0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5};
  /// Seconds the event rate is averaged over (whole seconds before the current one).
  static constexpr int kRateWindow = 10;

  void observe(std::string_view route_class, std::chrono::nanoseconds spent);
  void count_event();
  std::uint64_t events() const { return events_.load(); }
  /// Events per second over the last kRateWindow whole seconds.
  double event_rate() const;
  /// The histogram, the event counters and the resident memory, as exposition lines.
  std::string text() const;

 private:
  struct Histogram {
    std::array<std::uint64_t, kBounds.size() + 1> counts{};  ///< per bucket, not cumulative
    std::uint64_t count = 0;
    double sum = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Histogram, std::less<>> requests_;
  std::atomic<std::uint64_t> events_{0};
  /// Events per whole second of the steady clock, a ring of the last ones.
  std::array<std::uint64_t, kRateWindow + 2> per_second_{};
  std::array<std::int64_t, kRateWindow + 2> second_of_{};
};

/// The process's resident set size in bytes (0 when /proc cannot be read).
std::uint64_t resident_bytes();

}  // namespace manobra::service::detail
