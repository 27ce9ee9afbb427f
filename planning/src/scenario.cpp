// Scenario files: obstacles appearing and vanishing at mission times (YAML), located errors.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "manobra/planning/binding.h"

namespace manobra::planning {
namespace {

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  void error(const YAML::Mark& at, const std::string& message) {
    if (at.is_null()) {
      errors.push_back(fmt::format("{}: {}", name_, message));
    } else {
      errors.push_back(fmt::format("{}:{}:{}: {}", name_, at.line + 1, at.column + 1, message));
    }
  }
  void error(const YAML::Node& at, const std::string& message) { error(at.Mark(), message); }

  bool keys(const YAML::Node& map, std::initializer_list<std::string_view> allowed,
            std::string_view what) {
    bool ok = true;
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      bool known = false;
      std::string list;
      for (const auto a : allowed) {
        known = known || a == key;
        list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
      }
      if (!known) {
        error(kv.first, fmt::format("unknown key \"{}\" in {} (known: {})", key, what, list));
        ok = false;
      }
    }
    return ok;
  }

  std::optional<double> number(const YAML::Node& n, std::string_view what) {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      error(n, fmt::format("{} must be a number", what));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::vector<double>> numbers(const YAML::Node& n, std::size_t count,
                                             std::string_view what, std::string_view form) {
    if (!n.IsSequence() || n.size() != count) {
      error(n, fmt::format("{} must be a list of {} numbers [{}]", what, count, form));
      return std::nullopt;
    }
    std::vector<double> out;
    for (const auto& item : n) {
      auto v = number(item, fmt::format("each number of {}", what));
      if (!v) return std::nullopt;
      out.push_back(*v);
    }
    return out;
  }

  std::optional<world::Obstacle> shape(const YAML::Node& entry) {
    const YAML::Node box = entry["box"], sphere = entry["sphere"];
    if (box && sphere) {
      error(sphere, "an obstacle is a box or a sphere, not both");
      return std::nullopt;
    }
    if (box) {
      auto v = numbers(box, 6, "box", "x, y, z, size_x, size_y, size_z");
      if (!v) return std::nullopt;
      if ((*v)[3] <= 0 || (*v)[4] <= 0 || (*v)[5] <= 0) {
        error(box, "box sizes must be positive");
        return std::nullopt;
      }
      return world::Obstacle::box({(*v)[0], (*v)[1], (*v)[2]}, {(*v)[3], (*v)[4], (*v)[5]});
    }
    if (sphere) {
      auto v = numbers(sphere, 4, "sphere", "x, y, z, radius");
      if (!v) return std::nullopt;
      if ((*v)[3] <= 0) {
        error(sphere, "sphere radius must be positive");
        return std::nullopt;
      }
      return world::Obstacle::sphere({(*v)[0], (*v)[1], (*v)[2]}, (*v)[3]);
    }
    error(entry, "an obstacle needs box: [x, y, z, sx, sy, sz] or sphere: [x, y, z, r]");
    return std::nullopt;
  }

  std::optional<mission::Micros> time(const YAML::Node& n, std::string_view what) {
    auto v = number(n, what);
    if (!v) return std::nullopt;
    if (*v < 0) {
      error(n, fmt::format("{} must be seconds >= 0", what));
      return std::nullopt;
    }
    // As a mission's own times (TIME, SECONDS): at most 10^9 s, so that microseconds fit.
    if (*v > 1e9) {
      error(n, fmt::format("{} must be at most 1000000000 seconds", what));
      return std::nullopt;
    }
    return static_cast<mission::Micros>(std::llround(*v * 1e6));
  }

  void entry(const YAML::Node& e, std::vector<WorldEvent>& out) {
    if (!e.IsMap()) {
      error(e, "each obstacle is a map with box or sphere, appear and optionally vanish");
      return;
    }
    if (!keys(e, {"box", "sphere", "appear", "vanish"}, "an obstacle")) return;
    auto obstacle = shape(e);
    // Times are >= 0 once read; -1 marks "not given or refused" (plain integers, where
    // std::optional<int64_t> trips GCC 12's maybe-uninitialized at -O2).
    constexpr mission::Micros kNone = -1;
    mission::Micros appear = kNone, vanish = kNone;
    if (!e["appear"]) {
      error(e, "an obstacle needs appear: SECONDS (the mission time it appears)");
    } else if (auto t = time(e["appear"], "appear")) {
      appear = *t;
    }
    if (e["vanish"]) {
      if (auto t = time(e["vanish"], "vanish")) vanish = *t;
      if (vanish != kNone && appear != kNone && vanish <= appear) {
        error(e["vanish"], "vanish must come after appear");
        vanish = appear = kNone;
      }
    }
    if (!obstacle || appear == kNone) return;
    out.push_back({appear, *obstacle, false});
    if (vanish != kNone) out.push_back({vanish, *obstacle, true});
  }

  std::vector<std::string> errors;

 private:
  std::string name_;
};

}  // namespace

tl::expected<std::vector<WorldEvent>, std::vector<std::string>> parse_scenario(
    std::string_view text, const std::string& name) {
  Reader r(name);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    r.error(e.mark, e.msg);
    return tl::unexpected(r.errors);
  }
  std::vector<WorldEvent> events;
  if (!root.IsMap()) {
    r.error(root, "a scenario is a map with obstacles: [...]");
    return tl::unexpected(r.errors);
  }
  r.keys(root, {"obstacles"}, "a scenario");
  const YAML::Node list = root["obstacles"];
  if (!list) {
    r.error(root, "a scenario needs obstacles: [...]");
  } else if (!list.IsSequence()) {
    r.error(list, "obstacles must be a list");
  } else {
    for (const auto& e : list) r.entry(e, events);
  }
  if (!r.errors.empty()) return tl::unexpected(r.errors);
  return events;
}

tl::expected<std::vector<WorldEvent>, std::vector<std::string>> load_scenario(
    const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return tl::unexpected(std::vector<std::string>{file.string() + ": cannot read"});
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return parse_scenario(bytes.str(), file.string());
}

}  // namespace manobra::planning
