// A case (and the defaults, which take the same keys but name no mission).
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <unordered_map>

#include "spec_detail.h"

namespace manobra::batch::detail {

namespace {

using support::kMaxSeeds;

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return s != "." && s != "..";
}

/// Decimal digits only, within 64 bits.
bool whole_number(std::string_view s, std::uint64_t& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string_view::npos) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

std::vector<std::uint64_t> parse_seeds(support::Reader& r, const support::Node& n) {
  std::vector<std::uint64_t> out;
  const auto range = [&](const support::Node& at, std::uint64_t from, std::uint64_t to) {
    if (from > to) {
      r.error(at, fmt::format("seed range {}..{} is empty (from > to)", from, to));
    } else if (to - from >= kMaxSeeds) {
      r.error(at, fmt::format("seed range {}..{} has more than {} seeds", from, to, kMaxSeeds));
    } else {
      for (std::uint64_t s = from;; ++s) {
        out.push_back(s);
        if (s == to) break;
      }
    }
  };
  if (n.is_sequence()) {
    // Each seed names one trace file: a seed listed twice would run twice into the same one.
    // (A list is bounded by the document's own bound, support::kMaxTreeNodes.)
    if (n.size() == 0) r.error(n, "\"seeds\" is an empty list");
    std::unordered_map<std::uint64_t, support::Mark> first;
    for (const auto& item : n.items()) {
      const auto s = r.unsigned_int(item, "a seed");
      if (!s) continue;
      if (const auto [it, fresh] = first.emplace(*s, item.mark()); !fresh) {
        r.error(item, fmt::format("seed {} is listed twice (first at line {}, column {})", *s,
                                  it->second.line, it->second.column));
        continue;
      }
      out.push_back(*s);
    }
  } else if (n.is_map()) {
    r.check_keys(n, {"from", "to"}, "a seed range");
    if (!n["from"] || !n["to"]) {
      r.error(n, "a seed range needs \"from\" and \"to\" (both included)");
      return out;
    }
    const auto from = r.unsigned_int(n["from"], "\"from\"");
    const auto to = r.unsigned_int(n["to"], "\"to\"");
    if (from && to) range(n, *from, *to);
  } else if (n.is_scalar()) {
    const std::string s = n.scalar();
    const auto dots = s.find("..");
    if (dots == std::string::npos) {
      if (auto v = r.unsigned_int(n, "\"seeds\"")) out.push_back(*v);
    } else {
      std::uint64_t from = 0, to = 0;
      const bool ok = whole_number(s.substr(0, dots), from) && whole_number(s.substr(dots + 2), to);
      if (!ok)
        r.error(n, fmt::format("\"seeds\" \"{}\" is not a range FROM..TO of whole numbers", s));
      else
        range(n, from, to);
    }
  } else {
    r.error(n, "\"seeds\" must be a list, a range {from, to}, \"FROM..TO\" or one seed");
  }
  return out;
}

std::string parse_start(support::Reader& r, const support::Node& n) {
  std::vector<std::string> parts;
  if (n.is_sequence()) {
    for (const auto& item : n.items()) parts.push_back(item.is_scalar() ? item.scalar() : "?");
  } else if (n.is_scalar()) {
    std::string s = n.scalar();
    std::size_t from = 0;
    while (true) {
      const auto comma = s.find(',', from);
      parts.push_back(s.substr(from, comma - from));
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
  }
  bool ok = parts.size() == 3 || parts.size() == 4;
  std::string joined;
  for (auto& p : parts) {
    p.erase(0, p.find_first_not_of(' '));
    p.erase(p.find_last_not_of(' ') + 1);
    const auto v = support::decode_number(p);
    ok = ok && v && std::isfinite(*v);
    joined += (joined.empty() ? "" : ",") + p;
  }
  if (!ok) {
    r.error(n, "\"start\" must be x,y,z or x,y,z,yaw (numbers; a list or a text)");
    return {};
  }
  return joined;
}

TraceCondition parse_condition(support::Reader& r, const support::Node& n) {
  TraceCondition c;
  if (!n.is_map()) {
    r.error(n, "a trace condition is a map: {event: NAME, KEY: VALUE…, before: T, after: T}");
    return c;
  }
  if (!n["event"]) r.error(n, "a trace condition needs \"event\" (the trace's event name)");
  for (const auto& kv : n.entries()) {
    const std::string key = kv.key.scalar();
    const support::Node& v = kv.value;
    if (key == "event") {
      if (auto t = r.text(v, "\"event\"")) c.event = *t;
    } else if (key == "before") {
      c.before = r.number(v, "\"before\"");
    } else if (key == "after") {
      c.after = r.number(v, "\"after\"");
    } else if (key == "absent") {
      c.absent = r.boolean(v, "\"absent\"").value_or(false);
    } else if (v.is_scalar()) {
      c.match.emplace_back(key, v.scalar());
    } else {
      r.error(v, fmt::format("trace key \"{}\" must be matched by a single value", key));
    }
  }
  if (c.before && c.after && *c.after >= *c.before)
    r.error(n, "\"after\" must be earlier than \"before\"");
  c.text = c.event;
  for (const auto& [k, v] : c.match) c.text += fmt::format(" {}={}", k, v);
  if (c.after) c.text += fmt::format(" after {}", *c.after);
  if (c.before) c.text += fmt::format(" before {}", *c.before);
  return c;
}

void parse_expect(support::Reader& r, const support::Node& n, Expectations& e) {
  if (!n.is_map()) {
    r.error(n, "\"expect\" must be a map of expectations");
    return;
  }
  r.check_keys(n,
               {"result", "visited", "not_visited", "max_mission_time", "min_clearance",
                "no_collision", "trace"},
               "\"expect\"");
  if (const auto& v = n["result"]) {
    const auto t = v.is_scalar() ? v.scalar() : std::string();
    if (t == "completed" || t == "completed with failures" || t == "aborted" || t == "timeout" ||
        t == "failed")
      e.result = t;
    else if (t == "any")
      e.result.reset();
    else
      r.error(v, fmt::format("\"result\" must be completed, completed with failures, aborted, "
                             "timeout, failed or any (got \"{}\")",
                             t));
  }
  if (const auto& v = n["visited"]) e.visited = r.texts(v, "\"visited\"");
  if (const auto& v = n["not_visited"]) e.not_visited = r.texts(v, "\"not_visited\"");
  if (const auto& v = n["max_mission_time"])
    e.max_mission_time = r.positive(v, "\"max_mission_time\"");
  if (const auto& v = n["min_clearance"]) e.min_clearance = r.number(v, "\"min_clearance\"");
  if (const auto& v = n["no_collision"])
    e.no_collision = r.boolean(v, "\"no_collision\"").value_or(false);
  if (const auto& v = n["trace"]) {
    if (!v.is_sequence()) {
      r.error(v, "\"trace\" must be a list of trace conditions");
    } else {
      e.trace.clear();
      for (const auto& item : v.items()) e.trace.push_back(parse_condition(r, item));
    }
  }
}

}  // namespace

Case parse_case(support::Reader& r, const support::Node& node, const Case& defaults,
                bool is_defaults) {
  Case c = defaults;
  const auto m = node.mark();
  c.where = m.line == 0 ? r.file() : fmt::format("{}:{}:{}", r.file(), m.line, m.column);
  std::vector<std::string_view> keys{"map",    "vehicle",    "start",        "seeds",
                                     "events", "plugins",    "args",         "time_limit",
                                     "step",   "wall_limit", "memory_limit", "expect"};
  if (!is_defaults) {
    keys.push_back("name");
    keys.push_back("mission");
  }
  r.check_keys(node, keys, is_defaults ? "\"defaults\"" : "a case");
  if (!is_defaults) {
    if (const auto& v = node["mission"]) {
      if (auto p = r.existing_file(v, "mission")) c.mission = *p;
    } else {
      r.error(node, "a case needs \"mission\" (a mission file)");
    }
    if (const auto& v = node["name"]) {
      const auto t = v.is_scalar() ? v.scalar() : std::string();
      if (valid_name(t))
        c.name = t;
      else
        r.error(v, fmt::format("case name \"{}\" must be letters, digits, '_', '-' or '.'", t));
    } else if (!c.mission.empty()) {
      c.name = std::filesystem::path(c.mission).stem().string();
      if (!valid_name(c.name))
        r.error(node, "the mission's file name is not a valid case name; give \"name\"");
    }
  }
  if (const auto& v = node["map"]) {
    if (auto p = r.existing_file(v, "map")) c.map = *p;
  }
  if (const auto& v = node["vehicle"]) {
    if (auto t = r.text(v, "\"vehicle\"")) {
      // A kind (a bare word) or a file.
      const bool file_like = t->find('/') != std::string::npos || t->find('.') != std::string::npos;
      if (file_like) {
        if (auto p = r.existing_file(v, "vehicle")) c.vehicle = *p;
      } else {
        c.vehicle = *t;
      }
    }
  }
  if (const auto& v = node["start"]) c.start = parse_start(r, v);
  if (const auto& v = node["seeds"]) c.seeds = parse_seeds(r, v);
  if (const auto& v = node["events"]) c.events = r.texts(v, "\"events\"");
  if (const auto& v = node["plugins"]) {
    c.plugins.clear();
    if (v.is_sequence()) {
      for (const auto& item : v.items())
        if (auto p = r.existing_file(item, "plugin")) c.plugins.push_back(*p);
    } else if (auto p = r.existing_file(v, "plugin")) {
      c.plugins.push_back(*p);
    }
  }
  if (const auto& v = node["args"]) c.args = r.texts(v, "\"args\"");
  if (const auto& v = node["time_limit"]) {
    // 0: no mission-time limit (as `manobra run --until 0`).
    if (auto t = r.number(v, "\"time_limit\"")) {
      if (*t < 0)
        r.error(v, "\"time_limit\" must be ≥ 0 (0: no limit)");
      else if (*t > kMaxSeconds)
        r.error(v, "\"time_limit\" must be at most 1e9 s");
      else
        c.time_limit = *t;
    }
  }
  // Beyond these, the child's --until microseconds or the RLIMIT_AS bytes would overflow; the
  // step is what every child's --step takes.
  if (const auto& v = node["step"]) {
    if (auto t = r.positive(v, "\"step\"")) {
      if (*t < support::kMinStepSeconds || *t > support::kMaxStepSeconds)
        r.error(v, fmt::format("\"step\" must be from {} to {} s (as manobra run --step), not {}",
                               support::kMinStepSeconds, support::kMaxStepSeconds, *t));
      else
        c.step = *t;
    }
  }
  if (const auto& v = node["wall_limit"]) {
    if (auto t = r.positive(v, "\"wall_limit\"")) {
      if (*t > kMaxSeconds)
        r.error(v, "\"wall_limit\" must be at most 1e9 s");
      else
        c.wall_limit = *t;
    }
  }
  if (const auto& v = node["memory_limit"]) {
    if (auto t = r.unsigned_int(v, "\"memory_limit\" (MiB)")) {
      if (*t > kMaxMemoryMib)
        r.error(v, "\"memory_limit\" must be at most 1073741824 MiB");
      else
        c.memory_limit_mib = *t;
    }
  }
  if (const auto& v = node["expect"]) parse_expect(r, v, c.expect);
  return c;
}

}  // namespace manobra::batch::detail
