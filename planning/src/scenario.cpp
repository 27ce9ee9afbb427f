// Scenario files: obstacles appearing and vanishing at mission times (YAML), located errors.
#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "manobra/mission/limits.h"
#include "manobra/planning/binding.h"
#include "manobra/support/files.h"
#include "manobra/support/limits.h"
#include "manobra/support/reader.h"

namespace manobra::planning {
namespace {

using support::Node;

class ScenarioReader {
 public:
  explicit ScenarioReader(support::Reader& r) : r_(r) {}

  std::optional<world::Obstacle> shape(const Node& entry) {
    const Node& box = entry["box"];
    const Node& sphere = entry["sphere"];
    if (box && sphere) {
      r_.error(sphere, "an obstacle is a box or a sphere, not both");
      return std::nullopt;
    }
    if (box) {
      auto v = r_.numbers(box, 6, "box", "x, y, z, size_x, size_y, size_z");
      if (!v) return std::nullopt;
      if ((*v)[3] <= 0 || (*v)[4] <= 0 || (*v)[5] <= 0) {
        r_.error(box, "box sizes must be positive");
        return std::nullopt;
      }
      if (!within_distance(box, {(*v)[3], (*v)[4], (*v)[5]}, "box sizes")) return std::nullopt;
      return world::Obstacle::box({(*v)[0], (*v)[1], (*v)[2]}, {(*v)[3], (*v)[4], (*v)[5]});
    }
    if (sphere) {
      auto v = r_.numbers(sphere, 4, "sphere", "x, y, z, radius");
      if (!v) return std::nullopt;
      if ((*v)[3] <= 0) {
        r_.error(sphere, "sphere radius must be positive");
        return std::nullopt;
      }
      if (!within_distance(sphere, {(*v)[3]}, "sphere radius")) return std::nullopt;
      return world::Obstacle::sphere({(*v)[0], (*v)[1], (*v)[2]}, (*v)[3]);
    }
    r_.error(entry, "an obstacle needs box: [x, y, z, sx, sy, sz] or sphere: [x, y, z, r]");
    return std::nullopt;
  }

  /// Sizes and radii as a mission's own lengths: at most mission::limits::kMaxDistance.
  bool within_distance(const Node& n, std::initializer_list<double> values, std::string_view what) {
    for (const double v : values) {
      if (v > mission::limits::kMaxDistance) {
        r_.error(n, fmt::format("{} must be at most {} m (got {})", what,
                                mission::limits::kMaxDistance, v));
        return false;
      }
    }
    return true;
  }

  std::optional<mission::Micros> time(const Node& n, std::string_view what) {
    auto v = r_.number(n, what);
    if (!v) return std::nullopt;
    if (*v < 0) {
      r_.error(n, fmt::format("{} must be seconds >= 0", what));
      return std::nullopt;
    }
    // As a mission's own times (TIME, SECONDS): at most 10^9 s, so that microseconds fit.
    static_assert(support::kMaxSeconds == mission::limits::kMaxSeconds);
    if (*v > support::kMaxSeconds) {
      r_.error(n, fmt::format("{} must be at most 1000000000 seconds", what));
      return std::nullopt;
    }
    return static_cast<mission::Micros>(std::llround(*v * 1e6));
  }

  void entry(const Node& e, std::vector<WorldEvent>& out) {
    if (!e.is_map()) {
      r_.error(e, "each obstacle is a map with box or sphere, appear and optionally vanish");
      return;
    }
    if (!r_.check_keys(e, {"box", "sphere", "appear", "vanish"}, "an obstacle")) return;
    auto obstacle = shape(e);
    // Times are >= 0 once read; -1 marks "not given or refused" (plain integers, where
    // std::optional<int64_t> trips GCC 12's maybe-uninitialized at -O2).
    constexpr mission::Micros kNone = -1;
    mission::Micros appear = kNone, vanish = kNone;
    if (!e["appear"]) {
      r_.error(e, "an obstacle needs appear: SECONDS (the mission time it appears)");
    } else if (auto t = time(e["appear"], "appear")) {
      appear = *t;
    }
    if (e["vanish"]) {
      if (auto t = time(e["vanish"], "vanish")) vanish = *t;
      if (vanish != kNone && appear != kNone && vanish <= appear) {
        r_.error(e["vanish"], "vanish must come after appear");
        vanish = appear = kNone;
      }
    }
    if (!obstacle || appear == kNone) return;
    out.push_back({appear, *obstacle, false});
    if (vanish != kNone) out.push_back({vanish, *obstacle, true});
  }

 private:
  support::Reader& r_;
};

}  // namespace

tl::expected<std::vector<WorldEvent>, support::LocatedErrors> parse_scenario(
    std::string_view text, const std::string& name) {
  auto tree = support::parse_tree(text, name);
  if (!tree) return tl::unexpected(tree.error());
  const Node& root = *tree;
  support::Reader r(name);
  std::vector<WorldEvent> events;
  if (!root.is_map()) {
    r.error(root, "a scenario is a map with obstacles: [...]");
    return tl::unexpected(r.take_errors());
  }
  r.check_keys(root, {"obstacles"}, "a scenario");
  const Node& list = root["obstacles"];
  if (!list) {
    r.error(root, "a scenario needs obstacles: [...]");
  } else if (!list.is_sequence()) {
    r.error(list, "obstacles must be a list");
  } else {
    ScenarioReader reader(r);
    for (const auto& e : list.items()) reader.entry(e, events);
  }
  if (!r.ok()) return tl::unexpected(r.take_errors());
  return events;
}

tl::expected<std::vector<WorldEvent>, support::LocatedErrors> load_scenario(
    const std::filesystem::path& file) {
  auto text = support::read_file(file);
  if (!text)
    return tl::unexpected(support::LocatedErrors{{file.string(), 0, 0, text.error().message}});
  return parse_scenario(*text, file.string());
}

}  // namespace manobra::planning
