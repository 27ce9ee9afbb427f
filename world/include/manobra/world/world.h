// The owner of a map's collision state: one vehicle, its dynamic obstacles, the snapshots that
// CollisionChecker reads (collision.h).
#pragma once

#include <cstdint>
#include <memory>
#include <stop_token>
#include <string>
#include <tl/expected.hpp>

#include "manobra/world/collision.h"
#include "manobra/world/map.h"
#include "manobra/world/vehicle.h"

namespace manobra::world {

struct WorldOptions {
  double max_distance = 0.0;  ///< field truncation in m; 0 chooses max(2 m, 3 x bounding radius)
  /// The most memory the distance field's build may take (its dense grid over the map's bounds
  /// plus the block tables). A map whose bounds need more is refused before anything is
  /// allocated, with the figure and how to cut the map: 1 GiB by default.
  std::uint64_t max_field_bytes = std::uint64_t{1} << 30;
  /// Once requested, create() gives up (within a row of the field) with kStopped.
  std::stop_token stop = {};
};

/// The memory the distance field's build takes for a grid of `cells` cells in `blocks` blocks.
std::uint64_t field_build_bytes(std::uint64_t cells, std::uint64_t blocks);

/// create()'s error when WorldOptions::stop was requested.
constexpr const char* kStopped = "stopped while the map's distance field was being built";

namespace detail {
struct WorldAccess;  ///< defined in world/src only
}  // namespace detail

/// The owner of a map's collision state for one vehicle and its dynamic obstacles.
/// Consistency: each update builds a new immutable snapshot that shares every unchanged part
/// (copy-on-write 8x8x8 blocks) and publishes it with one pointer swap. checker() returns the
/// current snapshot; a planner holding it sees one consistent world for as long as it keeps it.
/// Thread-safety: all members may be called from any thread; updates are serialised.
class World {
 public:
  static tl::expected<World, std::string> create(std::shared_ptr<const Map> map,
                                                 const Vehicle& vehicle, WorldOptions options = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  CollisionChecker checker() const;
  /// Adds an obstacle (it must lie inside the map's bounds); the field is updated around it.
  tl::expected<ObstacleId, std::string> add_obstacle(const Obstacle& obstacle);
  tl::expected<void, std::string> remove_obstacle(ObstacleId id);

  struct State;

 private:
  friend struct detail::WorldAccess;
  explicit World(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace manobra::world
