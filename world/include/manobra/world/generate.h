// Deterministic generators of realistic worlds (same kind, options and seed: same bytes).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/world/map.h"

namespace manobra::world {

enum class MapKind { Tunnel, Warehouse, Forest, Urban, Cave, Maze };

std::string_view to_string(MapKind kind);
std::optional<MapKind> parse_map_kind(std::string_view text);

struct GeneratorOptions {
  std::uint64_t seed = 1;
  double resolution = 0.0;                         ///< 0: the kind's default
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< metres; 0 components: the kind's default
};

/// A place in a generated map that missions can name (home, tunnel_entry, ...).
struct NamedPoint {
  std::string name;
  Point point;
};

struct GeneratedMap {
  Map map;
  std::vector<NamedPoint> points;
};

/// The kind's defaults (resolution, size) filled into `options`.
GeneratorOptions with_defaults(MapKind kind, GeneratorOptions options);
/// Generates a map; errors when the size or resolution is out of range.
tl::expected<GeneratedMap, std::string> generate_map(MapKind kind, const GeneratorOptions& options);

}  // namespace manobra::world
