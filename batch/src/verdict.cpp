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

namespace {

/// Does the event match the condition (its event, its times, its fields)?
bool matches(const TraceCondition& c, const std::string& event, double t, const json& e) {
  if (event != c.event) return false;
  if (c.before && !(t < *c.before)) return false;
  if (c.after && !(t >= *c.after)) return false;
  for (const auto& [k, v] : c.match)
    if (!e.contains(k) || !same_value(e[k], v)) return false;
  return true;
}

}  // namespace

TraceReader::TraceReader(const Expectations& expect) : conditions_(expect.trace) {
  facts_.condition_hits.assign(conditions_.size(), 0);
}

tl::expected<void, std::string> TraceReader::add_too_long_line(std::size_t limit_bytes) {
  if (!error_.empty()) return tl::unexpected(error_);
  ++line_no_;
  error_ = fmt::format("trace line {}: longer than {} bytes", line_no_, limit_bytes);
  return tl::unexpected(error_);
}

tl::expected<void, std::string> TraceReader::add_line(std::string_view line) {
  if (!error_.empty()) return tl::unexpected(error_);
  ++line_no_;
  if (line.empty()) return {};
  const json e = json::parse(line, nullptr, false);
  if (e.is_discarded() || !e.is_object()) {
    error_ = fmt::format("trace line {}: not a JSON object", line_no_);
    return tl::unexpected(error_);
  }
  if (!e.contains("t") || !e["t"].is_number() || !e.contains("event") || !e["event"].is_string()) {
    error_ = fmt::format("trace line {}: no \"t\" and \"event\"", line_no_);
    return tl::unexpected(error_);
  }
  TraceFacts& f = facts_;
  ++f.events;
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
    // As many as the mission has maneuvers: the list is bounded by the model, not the trace.
    const auto m = e["maneuver"].get<std::string>();
    if (std::find(f.entered.begin(), f.entered.end(), m) == f.entered.end()) f.entered.push_back(m);
  } else if (ev == "collision") {
    if (f.collisions++ == 0) f.first_collision = t;
  } else if (ev == "error") {
    f.last_error = e.value("message", std::string());
    if (f.error_count++ < TraceFacts::kMaxErrors) f.errors.push_back(f.last_error);
  }
  for (const auto& [k, v] : e.items())
    if (is_clearance_key(k) && v.is_number()) {
      const double c = v.get<double>();
      f.least_clearance = f.clearances++ == 0 ? c : std::min(f.least_clearance, c);
    }
  for (std::size_t i = 0; i < conditions_.size(); ++i)
    if (matches(conditions_[i], ev, t, e)) ++f.condition_hits[i];
  return {};
}

tl::expected<TraceFacts, std::string> read_trace(std::string_view text,
                                                 const Expectations& expect) {
  TraceReader reader(expect);
  std::size_t from = 0;
  while (from < text.size()) {
    auto nl = text.find('\n', from);
    if (nl == std::string_view::npos) nl = text.size();
    if (auto ok = reader.add_line(text.substr(from, nl - from)); !ok)
      return tl::unexpected(ok.error());
    from = nl + 1;
  }
  return reader.take_facts();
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
    if (f.clearances == 0) {
      out.push_back(
          fmt::format("no clearance in the trace (expected at least {} m)", *x.min_clearance));
    } else if (f.least_clearance < *x.min_clearance) {
      out.push_back(fmt::format("minimum clearance {:g} m (at least {:g} m)", f.least_clearance,
                                *x.min_clearance));
    }
  }
  if (x.no_collision && f.collisions > 0)
    out.push_back(
        fmt::format("{} collision(s), the first at {}", f.collisions, seconds(f.first_collision)));
  for (std::size_t i = 0; i < x.trace.size(); ++i) {
    const TraceCondition& c = x.trace[i];
    const std::size_t hits = i < f.condition_hits.size() ? f.condition_hits[i] : 0;
    if (c.absent && hits > 0)
      out.push_back(fmt::format("trace has {} (it must not)", c.text));
    else if (!c.absent && hits == 0)
      out.push_back(fmt::format("trace has no {}", c.text));
  }
  return out;
}

}  // namespace manobra::batch
