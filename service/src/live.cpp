// A run's live state, kept as its trace grows.
#include "live.h"

#include <algorithm>
#include <chrono>

namespace manobra::service::detail {

namespace fs = std::filesystem;
using nlohmann::json;

void LiveState::on_line(std::string_view line) {
  ++events_;
  const auto e = json::parse(line, nullptr, false);
  if (!e.is_object()) return;
  const std::string name = e.value("event", "");
  const std::string seq = e.value("sequence", "");
  const std::string man = e.value("maneuver", "");
  last_t_ = e.value("t", json(nullptr));
  if (name == "maneuver_enter") maneuvers_[seq].insert(man);
  if (name == "maneuver_exit") maneuvers_[seq].erase(man);
  const std::string act = man + ":" + e.value("action", "");
  if (name == "action_start") actions_.insert(act);
  if (name == "action_end" || name == "action_halt") actions_.erase(act);
  if (name == "var_set" && e.contains("var")) variables_[e.value("var", "")] = e["value"];
  progress_.on_event(e);
}

json LiveState::report(double ahead) const {
  const double now = (last_t_.is_number() ? last_t_.get<double>() : 0.0) + ahead;
  json active = json::object();
  for (const auto& [seq, names] : maneuvers_)
    if (!names.empty()) active[seq] = names;
  return {{"active_maneuvers", active}, {"running_actions", actions_},
          {"variables", variables_},    {"t", last_t_},
          {"events", events_},          {"progress", progress_.report(now)}};
}

double mission_ahead(const fs::path& trace, double clock_rate) {
  if (clock_rate <= 0) return 0;
  std::error_code ec;
  const auto written = fs::last_write_time(trace, ec);
  if (ec) return 0;
  const double wall =
      std::chrono::duration<double>(fs::file_time_type::clock::now() - written).count();
  return clock_rate * std::max(0.0, wall);
}

std::shared_ptr<LiveRuns::Entry> LiveRuns::entry(std::int64_t id, const fs::path& trace) {
  std::lock_guard lock(mutex_);
  auto& e = entries_[id];
  if (e) {
    order_.erase(std::find(order_.begin(), order_.end(), id));
  } else {
    e = std::make_shared<Entry>();
    e->tail = std::make_unique<LineTail>(trace, kMaxLine);
  }
  order_.push_back(id);
  auto kept = e;  // before an eviction could reach it (it cannot: it is the newest)
  while (order_.size() > capacity_) {
    entries_.erase(order_.front());  // a request still holding it finishes with its own copy
    order_.pop_front();
  }
  return kept;
}

json LiveRuns::state(std::int64_t id, const fs::path& trace, bool active, double clock_rate) {
  const auto e = entry(id, trace);
  std::lock_guard lock(e->mutex);
  if (!e->final_report.is_null()) return e->final_report;
  bool got = false;
  e->tail->poll(
      [&](std::string_view line) {
        e->live.on_line(line);
        return true;
      },
      got);
  if (active) return e->live.report(mission_ahead(trace, clock_rate));
  // Ended before this read: the trace is whole. Its report is all that is kept from now on.
  e->final_report = e->live.report(0);
  e->live = LiveState();
  e->tail.reset();
  return e->final_report;
}

std::size_t LiveRuns::kept() {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

}  // namespace manobra::service::detail
