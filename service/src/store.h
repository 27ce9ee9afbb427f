// The runs' store: one SQLite database (WAL mode), one row per run. Every call takes the
// store's lock: safe from any thread.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tl/expected.hpp>
#include <vector>

struct sqlite3;

namespace manobra::service::detail {

struct RunRow {
  std::int64_t id = 0;
  std::string request;  ///< the request body as JSON text
  std::string mission;  ///< the mission as named (a path under the root, or "(text)")
  std::string map;      ///< the map as named, or empty
  std::string state;    ///< queued, running, completed, failed, aborted, timeout, …
  std::string result;   ///< the trace's mission_end result, or empty
  std::string detail;   ///< why it ended so (a signal, a limit, the child's last lines)
  std::string created, started, finished;  ///< UTC, ISO 8601; empty until then
  int exit_code = -1;
  std::string trace;            ///< the trace's path relative to the store's directory
  std::optional<double> speed;  ///< a real-time run's speed (1 unless asked); none: simulated
};

class Store {
 public:
  /// Opens (creating) the database; rows left queued or running become `interrupted`. A store
  /// made before a column was added gets it (the rows it has keep their values; theirs is null).
  static tl::expected<std::unique_ptr<Store>, std::string> open(const std::filesystem::path& file);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  /// A new queued row; its id.
  tl::expected<std::int64_t, std::string> insert(const std::string& request,
                                                 const std::string& mission, const std::string& map,
                                                 std::optional<double> speed = std::nullopt);
  void set_trace(std::int64_t id, const std::string& trace);
  void set_running(std::int64_t id);
  /// A started run's state while it goes on: running or paused.
  void set_state(std::int64_t id, const std::string& state);
  void set_finished(std::int64_t id, const std::string& state, const std::string& result,
                    const std::string& detail, int exit_code);
  std::optional<RunRow> get(std::int64_t id);
  /// Newest first; `state` empty: every state.
  std::vector<RunRow> list(const std::string& state, std::int64_t offset, std::int64_t limit);
  std::int64_t count(const std::string& state);
  std::map<std::string, std::int64_t> counts_by_state();
  /// How many rows the last open turned to `interrupted`.
  std::int64_t interrupted_at_open() const { return interrupted_; }

 private:
  Store() = default;
  std::mutex mutex_;
  sqlite3* db_ = nullptr;
  std::int64_t interrupted_ = 0;
};

/// Now, UTC, ISO 8601 with milliseconds: 2026-01-02T03:04:05.678Z.
std::string utc_now();

}  // namespace manobra::service::detail
