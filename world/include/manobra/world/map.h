// An OctoMap occupancy map behind manobra's own types. OctoMap stays inside the library.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>

#include "manobra/world/types.h"

namespace manobra::world {

/// Why a map could not be read or written; `text()` names the file first.
struct MapError {
  std::string file;
  std::string message;
  std::string text() const { return file + ": " + message; }
};

/// Counts describe the leaves of the octree (a leaf may be a coarse pruned cube).
struct MapStats {
  double resolution = 0.0;
  Aabb bounds;                        ///< metric bounds of all known leaves
  std::uint64_t occupied_leaves = 0;  ///< leaves above the occupancy threshold
  std::uint64_t free_leaves = 0;      ///< known leaves below it
  std::uint64_t unknown_voxels = 0;   ///< finest voxels inside `bounds` no leaf covers
  std::uint64_t total_voxels = 0;     ///< finest voxels inside `bounds`
  std::uint64_t nodes = 0;            ///< all octree nodes, inner ones included
  std::uint64_t memory_bytes = 0;     ///< OctoMap's own estimate of the tree in memory
  unsigned depth = 16;
};

/// Result of a ray cast: where the ray stopped, and whether it stopped at an obstacle.
struct RayHit {
  bool hit = false;
  Point point = Point::Zero();  ///< centre of the voxel that stopped the ray, or the ray's end
  double distance = 0.0;
};

/// File formats OctoMap writes: binary (.bt, occupied/free only) and full (.ot, log-odds values).
enum class MapFormat { Binary, Full };

namespace detail {
struct MapAccess;  ///< defined in world/src/detail/map_impl.h only
}  // namespace detail

/// An occupancy map (octomap::OcTree inside). Movable, not copyable.
/// Thread-safety: const members may be called from many threads at once; the mutating members
/// (set_voxel, set_box, prune) must not run concurrently with anything else on the same map.
class Map {
 public:
  /// An empty map (everything unknown) with the given voxel size in metres.
  explicit Map(double resolution);
  ~Map();
  Map(Map&&) noexcept;
  Map& operator=(Map&&) noexcept;

  /// The largest map file read: 1 GiB, already some 10^8 nodes and tens of GiB as a tree.
  static constexpr std::uint64_t kMaxFileBytes = std::uint64_t{1} << 30;

  /// Reads a .bt or .ot file (chosen by its first line). Only a regular file of at most
  /// kMaxFileBytes is read (a FIFO or a device is refused before it is opened). The stream is
  /// validated before OctoMap sees it: a truncated, foreign, too deep or oversized file is an
  /// error naming the file.
  static tl::expected<Map, MapError> load(const std::filesystem::path& file);
  /// The same from bytes in memory; `name` is used in the errors.
  static tl::expected<Map, MapError> from_bytes(std::string_view bytes, const std::string& name);

  /// Writes .bt or, when the extension is .ot, the full format.
  tl::expected<void, MapError> save(const std::filesystem::path& file) const;
  /// The file's bytes, deterministic for a given tree.
  std::string to_bytes(MapFormat format) const;

  double resolution() const;
  Aabb bounds() const;
  MapStats stats() const;
  /// Occupancy of the finest voxel containing `p`.
  Occupancy occupancy(const Point& p) const;
  /// Walks voxels from `origin` along `direction` up to `max_range` metres (<= 0: unbounded,
  /// stopped at the map's bounds). Unknown voxels stop the ray when `unknown` is `occupied`.
  RayHit cast_ray(const Point& origin, const Eigen::Vector3d& direction, double max_range,
                  UnknownSpace unknown) const;

  /// Builders (generators use these): mark the finest voxel at `p`, or every voxel whose centre
  /// is inside `box`, free or occupied (`unknown` changes nothing: voxels start unknown and
  /// knowledge is not erased). Call prune() once when done.
  void set_voxel(const Point& p, Occupancy value);
  void set_box(const Aabb& box, Occupancy value);
  void prune();

  /// OctoMap-side state, defined only inside the library's sources.
  struct Impl;

 private:
  /// The library's sources reach the state through detail::map_impl() (src/detail/map_impl.h).
  friend struct detail::MapAccess;
  explicit Map(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace manobra::world
