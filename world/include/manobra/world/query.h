// What a place of the map is for one vehicle: free, occupied, unknown or outside the bounds (and
// by how much), the clearance there and the clearance the vehicle needs, and the nearest place
// the vehicle may occupy. What `manobra map probe` prints, and what every start and goal
// failure of `check` and `run` says.
//
// Thread-safety: pure functions of their arguments (the map and checker are only read).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/world/collision.h"
#include "manobra/world/map.h"
#include "manobra/world/types.h"

namespace manobra::world {

/// Whether the vehicle may be at a place and, when not, the first reason that holds.
enum class PlaceState {
  Fits,      ///< the vehicle's collision shape there touches nothing
  Outside,   ///< the point lies outside the map's bounds
  Occupied,  ///< the point itself is in an occupied voxel (or a dynamic obstacle)
  Unknown,   ///< the point is in unknown space and the vehicle's policy treats it as occupied
  TooClose,  ///< the point is free but the shape there reaches an obstacle
  NoFloor,   ///< a ground vehicle fits there but no floor holds it up (world/ground.h)
};

std::string_view to_string(PlaceState state);

struct ProbeOptions {
  double yaw = 0.0;  ///< heading of the vehicle at the point (radians)
  /// How far from the point (clamped into the bounds) the nearest place is looked for, in m.
  double max_radius = 10.0;
  /// The search walks cubic shells of cells, nearest first: kMaxShells of the map's resolution,
  /// then, when that found nothing, kMaxShells of max_radius / kMaxShells when those are larger.
  /// At most 2 x (2 x kMaxShells + 1)^3 cells in all, fixed before it starts.
  static constexpr int kMaxShells = 30;
};

struct Probe {
  Point point = Point::Zero();
  Aabb bounds;  ///< the map's bounds as the checker sees them (voxel aligned)
  /// The map's own knowledge of the voxel there (Unknown outside the bounds too).
  Occupancy occupancy = Occupancy::Unknown;
  /// How far outside the bounds, per axis (0 on an axis within them), and as one distance.
  Eigen::Vector3d outside_by = Eigen::Vector3d::Zero();
  double outside_distance = 0.0;
  /// Distance from the point to the nearest occupied cell for this checker (unknown space
  /// counts when the policy says so): exact to the cells' boxes out to `needed` plus a cell,
  /// beyond that a lower bound (at most the field's max_distance); 0 inside one or outside.
  double clearance = 0.0;
  /// The clearance the vehicle needs: the bounding radius of its collision shape (the shape
  /// grown by its safety margin). A shape that is not a sphere may fit with less.
  double needed = 0.0;
  PlaceState state = PlaceState::Outside;
  /// Ground vehicles: how far below the shape the floor may be (support_reach()), the top of the
  /// floor under the point, if any, and the centre height at which the vehicle stands on it.
  double support_reach = 0.0;
  std::optional<double> floor_top;
  std::optional<double> ride_height;
  UnknownSpace policy = UnknownSpace::Occupied;
  /// The nearest place found where the vehicle fits (same yaw), and its distance from `point`.
  std::optional<Point> nearest;
  double nearest_distance = 0.0;
  double searched_radius = 0.0;      ///< how far the search looked (m)
  std::uint64_t cells_searched = 0;  ///< cells checked by the search (bounded up front)
  /// No place found, the policy is `unknown: occupied` and the searched cells hold no free
  /// voxel but unknown ones: only a vehicle with `unknown: free` could be here.
  bool unknown_free_would_help = false;
};

/// Probes `p` for the checker's vehicle over `map` (the map the checker's world was made from).
/// The nearest place is searched only when the vehicle does not fit at `p`.
Probe probe(const Map& map, const CollisionChecker& checker, const Point& p,
            const ProbeOptions& options = {});

/// What is wrong at the place, in words: "outside the map's bounds by 0.50 m (x +0.50 m)",
/// "occupied", "in unknown space (the vehicle treats unknown space as occupied)", "too close to
/// an obstacle: clearance 0.31 m, needs 0.50 m"; "free" when it fits.
std::string describe_state(const Probe& probe);

/// The fix: "nearest free place for the vehicle: (1.00, 2.00, 1.50), 0.40 m away", or "no free
/// place for the vehicle within 10.00 m" (and, when it would help, "; the map has no free voxels
/// around: a vehicle with `unknown: free` may use its unknown space"). Empty when it fits.
std::string describe_fix(const Probe& probe);

/// The most places sample_free() gives, and the most tries it makes per place asked for.
constexpr std::size_t kMaxSamples = 10'000;
constexpr std::size_t kTriesPerSample = 1'000;

/// Up to `n` (at most kMaxSamples) places inside the bounds where the vehicle fits (heading 0),
/// to the millimetre, each at least `min_separation` m from the others: uniform tries,
/// deterministic for a seed,
/// at most kTriesPerSample x n of them (fewer places when they run out).
std::vector<Point> sample_free(const CollisionChecker& checker, std::size_t n, std::uint64_t seed,
                               double min_separation = 0.0);

/// "(x, y, z)" with two decimals.
std::string format_point(const Point& p);

}  // namespace manobra::world
