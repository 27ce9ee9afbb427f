// The immutable state behind a CollisionChecker: grid geometry, the effective octree FCL checks
// against, the distance field (copy-on-write blocks) and the dynamic obstacles.
#pragma once

#include <fcl/geometry/octree/octree.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <stop_token>
#include <vector>

#include "manobra/world/world.h"

namespace manobra::world::detail {

constexpr int kBlockBits = 3;
constexpr int kBlockSide = 1 << kBlockBits;  // 8 cells
constexpr int kBlockCells = kBlockSide * kBlockSide * kBlockSide;
constexpr int kUnitsPerCell = 8;  // field values are distances in 1/8 of a voxel
constexpr double kSqrt3 = 1.7320508075688772;

using Block = std::array<std::uint8_t, kBlockCells>;

/// Cells of the field: the map's voxel-aligned bounds plus one cell of padding on every side.
struct Grid {
  Eigen::Vector3i n = Eigen::Vector3i::Zero();       // cells
  Eigen::Vector3i nb = Eigen::Vector3i::Zero();      // blocks
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // corner of cell (0,0,0)
  double res = 1.0, inv = 1.0;
  std::array<int, 3> key0{};  // OctoMap key of cell (0,0,0)
  Aabb inner;                 // the map's bounds (grid without its padding), metres

  std::int64_t cells() const { return std::int64_t{n.x()} * n.y() * n.z(); }
  std::int64_t block_index(int bx, int by, int bz) const {
    return bx + std::int64_t{nb.x()} * (by + std::int64_t{nb.y()} * bz);
  }
  static int cell_in_block(int x, int y, int z) {
    return (x & (kBlockSide - 1)) | ((y & (kBlockSide - 1)) << kBlockBits) |
           ((z & (kBlockSide - 1)) << (2 * kBlockBits));
  }
  Point center(int x, int y, int z) const {
    return origin + (Eigen::Vector3d(x, y, z).array() + 0.5).matrix() * res;
  }
};

struct Field {
  std::vector<std::shared_ptr<const Block>> blocks;
  std::vector<const std::uint8_t*> data;  // blocks[i]->data(), for the hot path
  std::vector<std::uint8_t> low;          // smallest value of each 4x4x4 quarter: 8 per block
  static std::size_t low_index(std::size_t block, int x, int y, int z) {
    return block * 8 +
           static_cast<std::size_t>(((x >> 2) & 1) | (((y >> 2) & 1) << 1) | (((z >> 2) & 1) << 2));
  }
  void set_low(std::size_t block, const Block& b) {
    for (int k = 0; k < 8; ++k) {
      std::uint8_t m = 255;
      for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 4; ++y)
          for (int x = 0; x < 4; ++x)
            m = std::min(m, b[static_cast<std::size_t>(Grid::cell_in_block(
                                x + 4 * (k & 1), y + 4 * ((k >> 1) & 1), z + 4 * (k >> 2)))]);
      low[block * 8 + static_cast<std::size_t>(k)] = m;
    }
  }
  std::uint8_t at(const Grid& g, int x, int y, int z) const {
    return data[static_cast<std::size_t>(g.block_index(
        x >> kBlockBits, y >> kBlockBits, z >> kBlockBits))][Grid::cell_in_block(x, y, z)];
  }
};

/// The effective octree (occupied leaves only, unknown filled per policy) and FCL's object over
/// it, built when first asked for: a world opened from a prepared file answers most queries from
/// the field and reads the map's tree only for what FCL must decide. Thread-safe.
class EffectiveTree {
 public:
  using Make = std::function<std::shared_ptr<const octomap::OcTree>()>;
  explicit EffectiveTree(Make make) : make_(std::move(make)) {}
  /// Already built.
  explicit EffectiveTree(std::shared_ptr<const octomap::OcTree> tree) { set(std::move(tree)); }
  const fcl::CollisionObjectd* object() const {
    std::call_once(once_, [this] {
      if (!object_) set(make_());
    });
    return object_.get();
  }

 private:
  void set(std::shared_ptr<const octomap::OcTree> tree) const;
  Make make_;
  mutable std::once_flag once_;
  mutable std::shared_ptr<const octomap::OcTree> tree_;
  mutable std::shared_ptr<fcl::CollisionObjectd> object_;
};

/// Shared by every snapshot of one World.
struct Base {
  Grid grid;
  UnknownSpace policy = UnknownSpace::Occupied;
  int clamp_units = 255;  // field values saturate here
  std::shared_ptr<const EffectiveTree> tree;
  std::shared_ptr<const Field> field;  // the map alone
  // Surface voxels of the map alone (occupied cells with a free or outside-the-grid face
  // neighbour): eight words per block, one per z layer, bit x + 8 y. Dynamic obstacles are not
  // in it: the band test takes them as the boxes and spheres they are. Points into
  // `surface_words`, or into a prepared file's mapping (`mapped` keeps it).
  const std::uint64_t* surface = nullptr;
  std::vector<std::uint64_t> surface_words;
  std::shared_ptr<const void> mapped;
  std::vector<std::shared_ptr<const Block>> uniform;  // one shared block per value
  FieldStats stats;
};

/// The shared state of a world for `vehicle` over `map` (World::create's work but the snapshot).
tl::expected<std::shared_ptr<Base>, std::string> build_base(std::shared_ptr<const Map> map,
                                                            const Vehicle& vehicle,
                                                            const WorldOptions& options);
/// The field's range in 1/8 cells for `vehicle` at resolution `res`.
int clamp_units_for(const Vehicle& vehicle, double res, const WorldOptions& options);
/// Calls f(x, y, z, occupied) for every cell of `g` that a leaf of `tree` covers, at least
/// `margin` cells in from the grid's faces.
template <class F>
void for_leaf_cells(const octomap::OcTree& tree, const Grid& g, int margin, F&& f) {
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getIndexKey();
    const int span = 1 << (16 - it.getDepth());
    const bool occupied = tree.isNodeOccupied(*it);
    std::array<int, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      const auto s = static_cast<std::size_t>(a);
      lo[s] = std::max(margin, int{k[a]} - g.key0[s]);
      hi[s] = std::min(g.n[a] - 1 - margin, int{k[a]} + span - 1 - g.key0[s]);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) f(x, y, z, occupied);
  }
}

/// The occupied part of `map` (unknown space inside its bounds filled when `policy` says so).
/// When `map` is deferred and could not be read again, every cell of `closed` (if given) is
/// occupied instead.
std::shared_ptr<const octomap::OcTree> effective_tree(const Map& map, UnknownSpace policy,
                                                      const Grid* closed);
/// The 256 uniform blocks (one per value).
std::vector<std::shared_ptr<const Block>> uniform_blocks();
/// A World over `base`, with no obstacles.
World world_from_base(std::shared_ptr<const Base> base, const Vehicle& vehicle);

/// How many dynamic obstacles touch each cell (Grid::cell_in_block order), per block; null for a
/// block no obstacle touches. Copy-on-write like the field's blocks.
using CoverBlock = std::array<std::uint32_t, kBlockCells>;
struct Cover {
  std::vector<std::shared_ptr<const CoverBlock>> blocks;
  bool covered(const Grid& g, int x, int y, int z) const {
    const auto& b = blocks[static_cast<std::size_t>(
        g.block_index(x >> kBlockBits, y >> kBlockBits, z >> kBlockBits))];
    return b && (*b)[static_cast<std::size_t>(Grid::cell_in_block(x, y, z))] > 0;
  }
};

struct ObstacleEntry {
  ObstacleId id = 0;
  Obstacle obstacle;
  std::shared_ptr<fcl::CollisionObjectd> object;
};

}  // namespace manobra::world::detail

namespace manobra::world {
struct CollisionChecker::Snapshot {
  std::shared_ptr<const detail::Base> base;
  std::shared_ptr<const detail::Field> field;
  std::vector<detail::ObstacleEntry> obstacles;
  std::shared_ptr<const detail::Cover> cover;  // the obstacles' cells, counted
  std::uint64_t updated_cells = 0;             // FieldStats::updated_cells
  std::uint64_t obstacle_tests = 0;            // FieldStats::obstacle_tests
};
}  // namespace manobra::world

namespace manobra::world::detail {

/// Squared distances from cell centres to the nearest occupied box, in half cells squared,
/// truncated: the transform only needs to be exact below the cap (capping every pass at C gives
/// min(true distance^2, C)), so 16 bits are enough.
using Squared = std::uint16_t;
/// The cap for a field saturating at `clamp_units`.
Squared squared_cap(int clamp_units);

/// Builds the field of the whole grid from `d`: 0 for occupied cells, squared_cap() for the
/// others, x fastest. `d` is used as scratch space. nullptr once `stop` is requested.
std::shared_ptr<const Field> build_field(const Grid& g, std::vector<Squared>& d, int clamp_units,
                                         const std::vector<std::shared_ptr<const Block>>& uniform,
                                         const std::stop_token& stop = {});

/// Recomputes `field` over the cell box [lo, hi] (inclusive) with `occupied(x, y, z)` as the
/// occupancy; the returned field shares every block the box does not touch.
template <class Occ>
std::shared_ptr<const Field> update_field(const Grid& g, const Field& field, Eigen::Vector3i lo,
                                          Eigen::Vector3i hi, int clamp_units, const Occ& occupied);

/// Truncated squared box-distance transform (half cells^2) of a box of cells, in place: input 0
/// for occupied and `inf` (the cap) for free, x fastest; output min(distance^2, inf), the
/// distance being from each cell's centre to the nearest occupied cell's box. Once `stop` is
/// requested it returns (after at most one row), leaving `d` unfinished.
void distance_transform(std::vector<Squared>& d, const Eigen::Vector3i& n, Squared inf,
                        const std::stop_token& stop = {});

/// The surface masks (Base::surface) of a field.
std::vector<std::uint64_t> surface_masks(const Grid& g, const Field& field);

/// Squared distance (cells^2) from `f` (a position in cell units from the grid's origin) to the
/// nearest surface voxel box within `reach` cells; +infinity when there is none. Returns early
/// with a value below `stop_below` as soon as one is found; -1 when the window is too large to
/// enumerate (the caller must then ask FCL). Exact over the surface voxels: for
/// a position outside every occupied voxel, the nearest occupied point lies on a surface face.
double nearest_surface_sq(const Grid& g, const std::uint64_t* surface, const Eigen::Vector3d& f,
                          double reach, double stop_below);

/// Field value (1/8 cell, rounded down) of a squared distance in half cells.
std::uint8_t quantize(Squared sq, int clamp_units);

/// Cells whose voxel touches the obstacle, as an inclusive box (may be empty: lo > hi).
void obstacle_cells(const Grid& g, const Obstacle& o, Eigen::Vector3i& lo, Eigen::Vector3i& hi);
bool obstacle_touches(const Grid& g, const Obstacle& o, int x, int y, int z);

}  // namespace manobra::world::detail

#include "detail/field_update.h"
