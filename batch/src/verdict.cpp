// Trace facts and expectation checks.
#include "manobra/batch/verdict.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace manobra::batch {

namespace {

using nlohmann::json;

/// Does the trace value equal the spec's text? Numbers compare as numbers.
bool same_value(const json& v, const std::string& want) {
  if (v.is_string()) return v.get<std::string>() == want;
  if (v.is_boolean()) return (v.get<bool>() ? "true" : "false") == want;
  if (v.is_number()) {
    try {
      std::size_t used = 0;
      const double w = std::stod(want, &used);
      return used == want.size() && v.get<double>() == w;
    } catch (const std::exception&) {
      return false;
    }
  }
  return false;
}

std::string seconds(double t) {
  return fmt::format("{:g} s", t);
}

}  // namespace

bool is_clearance_key(std::string_view key) {
  return key == "min_clearance" || key == "clearance";
}

tl::expected<TraceFacts, std::string> read_trace(std::string_view text) {
  TraceFacts f;
  std::size_t line_no = 0;
  std::size_t from = 0;
  while (from < text.size()) {
    auto nl = text.find('\n', from);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string_view line = text.substr(from, nl - from);
    from = nl + 1;
    ++line_no;
    if (line.empty()) continue;
    const json e = json::parse(line, nullptr, false);
    if (e.is_discarded() || !e.is_object())
      return tl::unexpected(fmt::format("trace line {}: not a JSON object", line_no));
    if (!e.contains("t") || !e["t"].is_number() || !e.contains("event") || !e["event"].is_string())
      return tl::unexpected(fmt::format("trace line {}: no \"t\" and \"event\"", line_no));
    f.lines.emplace_back(line);
    const std::string ev = e["event"].get<std::string>();
    const double t = e["t"].get<double>();
    if (ev == "mission_end") {
      f.ended = true;
      f.result = e.value("result", std::string());
      f.end_message = e.value("message", std::string());
      if (e.contains("failed_actions") && e["failed_actions"].is_number_integer())
        f.failed_actions = e["failed_actions"].get<std::int64_t>();
      f.mission_time = t;
    } else if (ev == "maneuver_enter" && e.contains("maneuver") && e["maneuver"].is_string()) {
      const auto m = e["maneuver"].get<std::string>();
      if (std::find(f.entered.begin(), f.entered.end(), m) == f.entered.end())
        f.entered.push_back(m);
    } else if (ev == "collision") {
      if (f.collisions++ == 0) f.first_collision = t;
    } else if (ev == "error") {
      f.errors.push_back(e.value("message", std::string()));
    }
    for (const auto& [k, v] : e.items())
      if (is_clearance_key(k) && v.is_number()) f.clearances.push_back(v.get<double>());
  }
  return f;
}

std::vector<std::string> check(const Expectations& x, const TraceFacts& f) {
  std::vector<std::string> out;
  if (!f.ended) {
    out.push_back("the trace has no mission_end");
    return out;
  }
  if (x.result && f.result != *x.result) {
    // A run whose actions failed says which, as its mission_end does.
    out.push_back(
        f.failed_actions > 0
            ? fmt::format("result {} (expected {}): {}", f.result, *x.result, f.end_message)
            : fmt::format("result {} (expected {})", f.result, *x.result));
  }
  for (const auto& m : x.visited)
    if (std::find(f.entered.begin(), f.entered.end(), m) == f.entered.end())
      out.push_back(fmt::format("maneuver {} was never visited", m));
  for (const auto& m : x.not_visited)
    if (std::find(f.entered.begin(), f.entered.end(), m) != f.entered.end())
      out.push_back(fmt::format("maneuver {} was visited (it must not be)", m));
  if (x.max_mission_time && f.mission_time > *x.max_mission_time)
    out.push_back(fmt::format("mission time {} (at most {})", seconds(f.mission_time),
                              seconds(*x.max_mission_time)));
  if (x.min_clearance) {
    if (f.clearances.empty()) {
      out.push_back(
          fmt::format("no clearance in the trace (expected at least {} m)", *x.min_clearance));
    } else {
      const double least = *std::min_element(f.clearances.begin(), f.clearances.end());
      if (least < *x.min_clearance)
        out.push_back(
            fmt::format("minimum clearance {:g} m (at least {:g} m)", least, *x.min_clearance));
    }
  }
  if (x.no_collision && f.collisions > 0)
    out.push_back(
        fmt::format("{} collision(s), the first at {}", f.collisions, seconds(f.first_collision)));
  for (const auto& c : x.trace) {
    std::size_t hits = 0;
    for (const auto& line : f.lines) {
      const json e = json::parse(line, nullptr, false);
      if (e["event"].get<std::string>() != c.event) continue;
      const double t = e["t"].get<double>();
      if (c.before && !(t < *c.before)) continue;
      if (c.after && !(t >= *c.after)) continue;
      bool all = true;
      for (const auto& [k, v] : c.match) all = all && e.contains(k) && same_value(e[k], v);
      if (all) ++hits;
    }
    if (c.absent && hits > 0)
      out.push_back(fmt::format("trace has {} (it must not)", c.text));
    else if (!c.absent && hits == 0)
      out.push_back(fmt::format("trace has no {}", c.text));
  }
  return out;
}

}  // namespace manobra::batch
