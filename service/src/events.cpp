// The trace as it grows: Server-Sent Events.
#include <fmt/format.h>

#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include "api.h"
#include "line_tail.h"

namespace manobra::service::detail {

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

}  // namespace manobra::service::detail
