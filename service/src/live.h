// A run's live state (GET /api/v1/runs/{id}, `live`), kept as its trace grows instead of read
// from the whole trace on each request (docs/service.md, "Live state").
//
// Thread-safety: LiveState has none (one owner feeds and reports). LiveRuns: every member may
// be called from any thread; its map takes one lock, each run's state its own, so that requests
// about different runs do not wait for each other.
//
// Memory: a run's state holds the active maneuvers per sequence, the running actions, the
// variables and the planning legs in progress, each at most what the mission declares (its text
// is bounded by the request's body limit), and one partial line of at most kMaxLine bytes; an
// ended run's, its last report only. At most `capacity` runs are kept, the least recently asked
// for forgotten first (a forgotten active run's state is built again from the start of its
// trace when next asked for: slower, never different).
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>

#include "line_tail.h"
#include "progress.h"

namespace manobra::service::detail {

/// A trace line longer than this is counted as an event but not read (no engine event is).
constexpr std::size_t kMaxLine = 1u << 20;

class LiveState {
 public:
  /// Takes the trace's lines in order.
  void on_line(std::string_view line);
  /// The state after the lines so far; `ahead`: mission seconds gone by since the last event (a
  /// real-time run's clock goes on between events).
  nlohmann::json report(double ahead) const;

 private:
  Progress progress_;
  std::map<std::string, std::set<std::string>> maneuvers_;
  std::set<std::string> actions_;
  nlohmann::json variables_ = nlohmann::json::object();
  std::uint64_t events_ = 0;
  nlohmann::json last_t_ = nullptr;
};

/// The mission seconds gone by since `trace` was last written, at `clock_rate` mission seconds
/// per wall second (0: none, the clock does not run).
double mission_ahead(const std::filesystem::path& trace, double clock_rate);

class LiveRuns {
 public:
  explicit LiveRuns(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  /// The live state of run `id`, from the lines of `trace` appended since the last call.
  /// `active`: whether the run was queued or running before this call (read first: a run seen
  /// ended has written its whole trace, and its report is kept from then on); `clock_rate`: as
  /// mission_ahead's.
  nlohmann::json state(std::int64_t id, const std::filesystem::path& trace, bool active,
                       double clock_rate);

  /// How many runs have a state or a report kept (at most the capacity).
  std::size_t kept();

 private:
  struct Entry {
    std::mutex mutex;  ///< guards everything below
    std::unique_ptr<LineTail> tail;
    LiveState live;
    nlohmann::json final_report;  ///< null until the run is seen ended
  };
  /// Run `id`'s entry (a new one when it has none), now the most recently asked for.
  std::shared_ptr<Entry> entry(std::int64_t id, const std::filesystem::path& trace);

  std::size_t capacity_;
  std::mutex mutex_;  ///< guards the two below
  std::map<std::int64_t, std::shared_ptr<Entry>> entries_;
  std::deque<std::int64_t> order_;  ///< the ids of entries_, least recently asked for first
};

}  // namespace manobra::service::detail
