// The trace as it grows: Server-Sent Events, and the run's live state.
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "api.h"
#include "progress.h"

namespace manobra::service::detail {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// The event name of a trace line (its keys come in a fixed order: t, event, …).
std::string_view event_name(std::string_view line) {
  constexpr std::string_view kKey = "\"event\":\"";
  const auto at = line.find(kKey);
  if (at == std::string_view::npos) return "message";
  const auto from = at + kKey.size();
  const auto to = line.find('"', from);
  return to == std::string_view::npos ? "message" : line.substr(from, to - from);
}

/// Reads a growing file's whole lines as they come.
class LineTail {
 public:
  explicit LineTail(fs::path path) : path_(std::move(path)) {}
  ~LineTail() {
    if (fd_ >= 0) ::close(fd_);
  }
  LineTail(const LineTail&) = delete;
  LineTail& operator=(const LineTail&) = delete;

  /// Calls `line` for each whole line appended since the last call; false when `line` did.
  template <class F>
  bool poll(F&& line, bool& got) {
    got = false;
    if (fd_ < 0) fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd_ < 0) return true;
    char chunk[65536];
    for (;;) {
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n <= 0) return true;
      got = true;
      pending_.append(chunk, static_cast<std::size_t>(n));
      std::size_t from = 0;
      for (std::size_t nl; (nl = pending_.find('\n', from)) != std::string::npos; from = nl + 1)
        if (!line(std::string_view(pending_).substr(from, nl - from))) return false;
      pending_.erase(0, from);
    }
  }

 private:
  fs::path path_;
  int fd_ = -1;
  std::string pending_;
};

}  // namespace

Reply events_reply(ApiContext& api, std::int64_t id, std::uint64_t last_id) {
  Reply r;
  r.content_type = "text/event-stream";
  r.stream = [&api, id, last_id](Stream& out) {
    LineTail tail(api.runs->trace_path(id));
    std::uint64_t seq = 0;
    auto beat = Clock::now();
    const auto send = [&](std::string_view line) {
      if (++seq <= last_id) return true;
      const std::string event =
          fmt::format("id: {}\nevent: {}\ndata: {}\n\n", seq, event_name(line), line);
      if (!out.write(event)) return false;
      api.metrics.count_event();
      return true;
    };
    bool ended = false;
    while (!out.stopping()) {
      // Whether it was active is read before the file: a run seen ended has written it all.
      const bool active = api.runs->active(id);
      bool got = false;
      if (!tail.poll(send, got)) return;
      if (got) continue;
      if (!active) {
        ended = true;
        break;
      }
      if (Clock::now() - beat > std::chrono::duration<double>(api.heartbeat)) {
        if (!out.write(": heartbeat\n\n")) return;
        beat = Clock::now();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (!ended) return;
    const auto row = api.store->get(id);
    const std::string state = row ? row->state : "unknown";
    out.write(fmt::format("event: end\ndata: {{\"id\":{},\"state\":\"{}\"}}\n\n", id, state));
  };
  return r;
}

Reply multiplexed_reply(ApiContext& api, std::vector<std::int64_t> ids,
                        std::map<std::int64_t, std::uint64_t> last) {
  Reply r;
  r.content_type = "text/event-stream";
  r.stream = [&api, ids = std::move(ids), last = std::move(last)](Stream& out) mutable {
    struct Watched {
      std::int64_t id;
      std::unique_ptr<LineTail> tail;
      std::uint64_t seq = 0, from = 0;
      bool ended = false;
    };
    std::vector<Watched> runs;
    for (const auto id : ids)
      runs.push_back({id, std::make_unique<LineTail>(api.runs->trace_path(id)), 0, last[id]});
    const auto position = [&] {
      std::string id;
      for (const auto& w : runs) id += fmt::format("{}{}:{}", id.empty() ? "" : ",", w.id, w.seq);
      return id;
    };
    auto beat = Clock::now();
    std::size_t ended = 0;
    while (!out.stopping() && ended < runs.size()) {
      bool any = false;
      for (auto& w : runs) {
        if (w.ended) continue;
        const bool active = api.runs->active(w.id);
        bool got = false;
        const auto send = [&](std::string_view line) {
          if (++w.seq <= w.from) return true;
          api.metrics.count_event();
          return out.write(
              fmt::format("id: {}\nevent: {}\ndata: {{\"run\":{},\"seq\":{},\"line\":{}}}\n\n",
                          position(), event_name(line), w.id, w.seq, line));
        };
        if (!w.tail->poll(send, got)) return;
        any = any || got;
        if (got || active) continue;
        w.ended = true;
        ++ended;
        const auto row = api.store->get(w.id);
        if (!out.write(fmt::format("id: {}\nevent: end\ndata: {{\"id\":{},\"state\":\"{}\"}}\n\n",
                                   position(), w.id, row ? row->state : "unknown")))
          return;
      }
      if (any) continue;
      if (Clock::now() - beat > std::chrono::duration<double>(api.heartbeat)) {
        if (!out.write(": heartbeat\n\n")) return;
        beat = Clock::now();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  };
  return r;
}

nlohmann::json live_state(const fs::path& trace, double clock_rate) {
  std::ifstream in(trace, std::ios::binary);
  Progress progress;
  std::map<std::string, std::set<std::string>> maneuvers;
  std::set<std::string> actions;
  nlohmann::json variables = nlohmann::json::object();
  std::uint64_t events = 0;
  nlohmann::json last_t = nullptr;
  std::string line;
  std::size_t bytes = 0;
  constexpr std::size_t kMaxBytes = 64u << 20;  // beyond: the live state of the first 64 MiB
  while (bytes < kMaxBytes && std::getline(in, line)) {
    bytes += line.size() + 1;
    ++events;
    const auto e = nlohmann::json::parse(line, nullptr, false);
    if (!e.is_object()) continue;
    const std::string name = e.value("event", "");
    const std::string seq = e.value("sequence", "");
    const std::string man = e.value("maneuver", "");
    last_t = e.value("t", nlohmann::json(nullptr));
    if (name == "maneuver_enter") maneuvers[seq].insert(man);
    if (name == "maneuver_exit") maneuvers[seq].erase(man);
    const std::string act = man + ":" + e.value("action", "");
    if (name == "action_start") actions.insert(act);
    if (name == "action_end" || name == "action_halt") actions.erase(act);
    if (name == "var_set" && e.contains("var")) variables[e.value("var", "")] = e["value"];
    progress.on_event(e);
  }
  double now = last_t.is_number() ? last_t.get<double>() : 0.0;
  // A real-time run's clock goes on between events: the wall time since the trace was last
  // written, times the run's speed, is mission time too.
  std::error_code ec;
  const auto written = fs::last_write_time(trace, ec);
  if (clock_rate > 0 && !ec)
    now +=
        clock_rate *
        std::max(0.0,
                 std::chrono::duration<double>(fs::file_time_type::clock::now() - written).count());
  nlohmann::json active = nlohmann::json::object();
  for (const auto& [seq, names] : maneuvers)
    if (!names.empty()) active[seq] = names;
  return {{"active_maneuvers", active}, {"running_actions", actions},
          {"variables", variables},     {"t", last_t},
          {"events", events},           {"progress", progress.report(now)}};
}

}  // namespace manobra::service::detail
