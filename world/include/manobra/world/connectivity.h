// Free-space connectivity for one vehicle, in brief: how many separate regions of the map the
// vehicle may move in, and how large the largest is. What `manobra map info` reports, so that a
// user knows whether a goal can be reached at all before planning towards it.
//
// Thread-safety: a pure function of its arguments (the checker is only read).
#pragma once

#include <cstdint>

#include "manobra/world/collision.h"
#include "manobra/world/types.h"

namespace manobra::world {

/// The most lattice points free_connectivity() checks: the lattice is made coarser (a whole
/// number of voxels) until it fits, before the walk starts.
constexpr std::uint64_t kMaxConnectivityPoints = 8'000'000;

struct Connectivity {
  /// The lattice: points at the centres of cells `step` m apart over the checker's bounds.
  double step = 0.0;
  Eigen::Vector3i points = Eigen::Vector3i::Zero();  ///< lattice points per axis
  std::uint64_t checked = 0;                         ///< points checked (all of the lattice)
  std::uint64_t free = 0;                            ///< points where the vehicle fits (heading 0)
  std::uint64_t components = 0;                      ///< 6-connected groups of free points
  std::uint64_t largest = 0;                         ///< free points in the largest group
  Aabb largest_extent;  ///< the box of the largest group's points (empty: none)
  /// The step is at most the vehicle's bounding radius, so the straight line between two
  /// neighbouring free points never passes through an obstacle; false when the cap on points
  /// forced a coarser lattice (then thin walls may be stepped over: a rough figure).
  bool fine = true;
};

/// Labels the free lattice points of the checker's world into 6-connected groups. The lattice
/// step is the map's resolution, times the smallest whole factor that keeps the point count at
/// most `max_points` (and at most kMaxConnectivityPoints); work and memory are fixed by the
/// point count (two bits a point and a queue no longer than the points).
Connectivity free_connectivity(const CollisionChecker& checker,
                               std::uint64_t max_points = kMaxConnectivityPoints);

}  // namespace manobra::world
