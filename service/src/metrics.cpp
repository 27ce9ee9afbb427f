#include "metrics.h"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>

namespace manobra::service::detail {

namespace {

std::int64_t steady_second() {
  return std::chrono::duration_cast<std::chrono::seconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// The path's segments, up to four, undecoded.
std::array<std::string_view, 5> segments(std::string_view path, std::size_t& n) {
  std::array<std::string_view, 5> out{};
  n = 0;
  if (!path.empty() && path.front() == '/') path.remove_prefix(1);
  while (n < out.size()) {
    const auto slash = path.find('/');
    out[n++] = path.substr(0, slash);
    if (slash == std::string_view::npos) break;
    path.remove_prefix(slash + 1);
  }
  if (n > 1 && out[n - 1].empty()) --n;
  return out;
}

}  // namespace

std::string_view route_class(std::string_view method, std::string_view path) {
  std::size_t n = 0;
  const auto s = segments(path, n);
  if (n == 1 && s[0].empty()) return "page";
  if (n == 1 && s[0] == "metrics") return "metrics";
  if (n < 3 || s[0] != "api" || s[1] != "v1") return "other";
  if (s[2] == "health" && n == 3) return "health";
  if (s[2] == "check" && n == 3) return "check";
  if (s[2] == "maps") return "maps";
  if (s[2] == "events" && n == 3) return "events";
  if (s[2] != "runs") return "other";
  if (n == 3) return "runs";
  if (n == 4) return "run";
  if (n > 5) return "other";
  if (s[4] == "events") return "events";
  if (method == "POST") return "control";
  return "files";
}

void Metrics::observe(std::string_view cls, std::chrono::nanoseconds spent) {
  const double seconds = std::chrono::duration<double>(spent).count();
  std::size_t bucket = 0;
  while (bucket < kBounds.size() && seconds > kBounds[bucket]) ++bucket;
  std::lock_guard lock(mutex_);
  auto it = requests_.find(cls);
  if (it == requests_.end()) it = requests_.emplace(std::string(cls), Histogram{}).first;
  ++it->second.counts[bucket];
  ++it->second.count;
  it->second.sum += seconds;
}

void Metrics::count_event() {
  events_.fetch_add(1);
  const std::int64_t now = steady_second();
  const auto slot = static_cast<std::size_t>(now % static_cast<std::int64_t>(per_second_.size()));
  std::lock_guard lock(mutex_);
  if (second_of_[slot] != now) {
    second_of_[slot] = now;
    per_second_[slot] = 0;
  }
  ++per_second_[slot];
}

double Metrics::event_rate() const {
  const std::int64_t now = steady_second();
  std::uint64_t total = 0;
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < per_second_.size(); ++i)
    if (second_of_[i] < now && second_of_[i] >= now - kRateWindow) total += per_second_[i];
  return static_cast<double>(total) / kRateWindow;
}

std::string Metrics::text() const {
  std::string out =
      "# HELP manobra_http_request_duration_seconds Time to answer a request (streams: to "
      "their header), by route class.\n# TYPE manobra_http_request_duration_seconds histogram\n";
  {
    std::lock_guard lock(mutex_);
    for (const auto& [cls, h] : requests_) {
      std::uint64_t cumulative = 0;
      for (std::size_t i = 0; i < kBounds.size(); ++i) {
        cumulative += h.counts[i];
        out += fmt::format(
            "manobra_http_request_duration_seconds_bucket{{route=\"{}\",le=\"{}\"}} {}\n", cls,
            kBounds[i], cumulative);
      }
      out += fmt::format(
          "manobra_http_request_duration_seconds_bucket{{route=\"{}\",le=\"+Inf\"}} {}\n", cls,
          h.count);
      out += fmt::format("manobra_http_request_duration_seconds_sum{{route=\"{}\"}} {:.6f}\n", cls,
                         h.sum);
      out += fmt::format("manobra_http_request_duration_seconds_count{{route=\"{}\"}} {}\n", cls,
                         h.count);
    }
  }
  out += fmt::format(
      "# HELP manobra_sse_events_total Trace events sent to event-stream clients.\n"
      "# TYPE manobra_sse_events_total counter\nmanobra_sse_events_total {}\n",
      events());
  out += fmt::format(
      "# HELP manobra_sse_events_per_second Trace events sent per second, over the last {} s.\n"
      "# TYPE manobra_sse_events_per_second gauge\nmanobra_sse_events_per_second {:.1f}\n",
      kRateWindow, event_rate());
  out += fmt::format(
      "# HELP manobra_resident_memory_bytes The service's resident set size.\n"
      "# TYPE manobra_resident_memory_bytes gauge\nmanobra_resident_memory_bytes {}\n",
      resident_bytes());
  return out;
}

std::uint64_t resident_bytes() {
  std::ifstream in("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0;
  return resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

}  // namespace manobra::service::detail
