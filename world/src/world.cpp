// World: builds the shared base (effective octree, FCL object, distance field) and publishes
// immutable snapshots as dynamic obstacles come and go.
#include "manobra/world/world.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fmt/format.h>

#include <chrono>
#include <mutex>

#include "detail/map_impl.h"
#include "detail/snapshot.h"

namespace manobra::world {
namespace {

using detail::Base;
using detail::Grid;
using octomap::OcTreeKey;
using octomap::OcTreeNode;

constexpr unsigned kDepth = 16;

struct KeyBox {
  std::array<unsigned, 3> lo{}, hi{};  // inclusive
};

// The occupied part of `src` below `sn` (a cube of 2^(16-depth) keys at `corner`); unknown cubes
// inside `g` become occupied when `fill` is set. `sn` is null for a cube nobody observed.
detail::TmpNode copy_occupied(const octomap::OcTree& src, const OcTreeNode* sn, unsigned depth,
                              const std::array<unsigned, 3>& corner, bool fill, const KeyBox& g) {
  detail::TmpNode t;
  const unsigned span = 1U << (kDepth - depth);
  if (sn == nullptr) {
    if (!fill) return t;
    bool inside = true, touches = true;
    for (std::size_t a = 0; a < 3; ++a) {
      const unsigned last = corner[a] + span - 1;
      inside = inside && corner[a] >= g.lo[a] && last <= g.hi[a];
      touches = touches && last >= g.lo[a] && corner[a] <= g.hi[a];
    }
    if (!touches) return t;
    if (inside) {
      t.kind = 2;
      return t;
    }
  } else if (!src.nodeHasChildren(sn)) {
    t.kind = src.isNodeOccupied(sn) ? 2 : 0;
    return t;
  }
  const unsigned half = span / 2;
  t.kids = std::make_unique<detail::TmpNode[]>(8);
  for (unsigned i = 0; i < 8; ++i) {
    const OcTreeNode* child =
        sn != nullptr && src.nodeChildExists(sn, i) ? src.getNodeChild(sn, i) : nullptr;
    t.kids[i] = copy_occupied(src, child, depth + 1,
                              {corner[0] + ((i & 1) ? half : 0), corner[1] + ((i & 2) ? half : 0),
                               corner[2] + ((i & 4) ? half : 0)},
                              fill, g);
  }
  t.settle();
  return t;
}

struct ObstacleBuild {
  std::shared_ptr<fcl::CollisionObjectd> object;
};

std::shared_ptr<fcl::CollisionObjectd> make_obstacle_object(const Obstacle& o) {
  std::shared_ptr<fcl::CollisionGeometryd> geom;
  if (o.kind == Obstacle::Kind::Box)
    geom = std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), o.size.z());
  else
    geom = std::make_shared<fcl::Sphered>(o.radius);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = o.center;
  auto obj = std::make_shared<fcl::CollisionObjectd>(geom, tf);
  obj->computeAABB();
  return obj;
}

}  // namespace

struct World::State {
  Vehicle vehicle;
  std::mutex write;            // serialises updates
  mutable std::mutex publish;  // guards `current` for the pointer copy only
  std::shared_ptr<const CollisionChecker::Snapshot> current;
  ObstacleId next_id = 1;
};

World::World(std::unique_ptr<State> state) : state_(std::move(state)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

std::uint64_t field_build_bytes(std::uint64_t cells, std::uint64_t blocks) {
  // The dense squared-distance grid, then per block: its pointers, its low-resolution summary and
  // its surface masks (uniform blocks are shared, so the blocks' own bytes are not counted).
  constexpr std::uint64_t kPerBlock =
      sizeof(std::shared_ptr<const detail::Block>) + sizeof(const std::uint8_t*) + 8 +
      detail::kBlockSide * sizeof(std::uint64_t) + sizeof(const detail::Block*);
  return cells * sizeof(detail::Squared) + blocks * kPerBlock;
}

namespace detail {

void EffectiveTree::set(std::shared_ptr<const octomap::OcTree> tree) const {
  tree_ = std::move(tree);
  auto fcl_tree = std::make_shared<fcl::OcTreed>(tree_);
  object_ = std::make_shared<fcl::CollisionObjectd>(fcl_tree, fcl::Transform3d::Identity());
  object_->computeAABB();
}

struct WorldAccess {
  static World make(std::unique_ptr<World::State> state) { return World(std::move(state)); }
};

int clamp_units_for(const Vehicle& vehicle, double res, const WorldOptions& options) {
  const double bounding = vehicle.collision_shape().bounding_radius();
  double max_distance =
      options.max_distance > 0.0 ? options.max_distance : std::max(2.0, 3.0 * bounding);
  max_distance = std::max(max_distance, 2.0 * (bounding + kSqrt3 * res));
  return static_cast<int>(std::clamp(std::floor(max_distance / res * kUnitsPerCell), 16.0, 255.0));
}

std::vector<std::shared_ptr<const Block>> uniform_blocks() {
  std::vector<std::shared_ptr<const Block>> uniform(256);
  for (int v = 0; v < 256; ++v) {
    auto b = std::make_shared<Block>();
    b->fill(static_cast<std::uint8_t>(v));
    uniform[static_cast<std::size_t>(v)] = std::move(b);
  }
  return uniform;
}

std::shared_ptr<const octomap::OcTree> effective_tree(const Map& map, UnknownSpace policy,
                                                      const Grid* closed) {
  const Map::Impl& impl = map_impl(map);
  const octomap::OcTree& src = impl.get();
  auto tree = std::make_shared<BuildTree>(src.getResolution());
  tree->setOccupancyThres(src.getOccupancyThres());
  OcTreeKey klo, khi;
  if (impl.deferred && !impl.deferred->error.empty() && closed != nullptr) {
    // The map could not be read again: the whole grid is taken as occupied, so that nothing
    // FCL would have to decide is ever called free.
    KeyBox box;
    for (std::size_t a = 0; a < 3; ++a) {
      box.lo[a] = static_cast<unsigned>(closed->key0[a] + 1);
      box.hi[a] = static_cast<unsigned>(closed->key0[a] + closed->n[static_cast<int>(a)] - 2);
    }
    TmpNode top = copy_occupied(src, nullptr, 0, {0, 0, 0}, true, box);
    if (top.kind != 0) emit_tmp(*tree, tree->make_root(), top);
  } else if (leaf_key_bounds(src, klo, khi)) {
    const KeyBox box{{klo[0], klo[1], klo[2]}, {khi[0], khi[1], khi[2]}};
    TmpNode top =
        copy_occupied(src, src.getRoot(), 0, {0, 0, 0}, policy == UnknownSpace::Occupied, box);
    if (top.kind != 0) emit_tmp(*tree, tree->make_root(), top);
  }
  tree->finish();
  return tree;
}

tl::expected<std::shared_ptr<Base>, std::string> build_base(std::shared_ptr<const Map> map,
                                                            const Vehicle& vehicle,
                                                            const WorldOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!map) return tl::unexpected(std::string("no map"));
  const octomap::OcTree& src = map_impl(*map).get();
  OcTreeKey klo, khi;
  if (!leaf_key_bounds(src, klo, khi)) return tl::unexpected(std::string("the map is empty"));
  auto base = std::make_shared<Base>();
  base->policy = vehicle.unknown;
  Grid& g = base->grid;
  g.res = src.getResolution();
  g.inv = 1.0 / g.res;
  for (int a = 0; a < 3; ++a) {
    g.key0[static_cast<std::size_t>(a)] = int{klo[a]} - 1;
    g.n[a] = int{khi[a]} - int{klo[a]} + 3;
  }
  const std::int64_t cells = g.cells();
  if (cells > (std::int64_t{1} << 32))
    return tl::unexpected(
        fmt::format("the map's grid of {}x{}x{} cells is too large", g.n.x(), g.n.y(), g.n.z()));
  g.nb = (g.n.array() + kBlockSide - 1) / kBlockSide;
  const auto blocks = static_cast<std::uint64_t>(g.nb.x()) * static_cast<std::uint64_t>(g.nb.y()) *
                      static_cast<std::uint64_t>(g.nb.z());
  if (const auto need = field_build_bytes(static_cast<std::uint64_t>(cells), blocks);
      need > options.max_field_bytes) {
    const Eigen::Vector3d extent = g.n.cast<double>() * g.res;
    return tl::unexpected(fmt::format(
        "the distance field over the map's bounds ({:.1f} x {:.1f} x {:.1f} m, {}x{}x{} cells at "
        "{} m) would need {:.0f} MiB, more than the {:.0f} MiB allowed: cut the map to the "
        "region the mission uses (for example with edit_octree -bbx from octomap-tools)",
        extent.x(), extent.y(), extent.z(), g.n.x(), g.n.y(), g.n.z(), g.res,
        static_cast<double>(need) / (1 << 20),
        static_cast<double>(options.max_field_bytes) / (1 << 20)));
  }
  g.origin = Eigen::Vector3d(g.key0[0] - 32768, g.key0[1] - 32768, g.key0[2] - 32768) * g.res;
  g.inner = Aabb{g.origin.array() + g.res, (g.origin + g.n.cast<double>() * g.res).array() - g.res};

  // Effective tree: occupied leaves, plus unknown space inside the bounds when it counts as
  // occupied.
  const auto tree = effective_tree(*map, base->policy, nullptr);

  if (options.stop.stop_requested()) return tl::unexpected(std::string(kStopped));
  // Occupancy grid of the field from the same effective tree.
  base->clamp_units = clamp_units_for(vehicle, g.res, options);
  const Squared far = squared_cap(base->clamp_units);
  std::vector<Squared> occupied(static_cast<std::size_t>(cells), far);
  const auto idx = [&](int x, int y, int z) {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(g.n.x()) *
               (static_cast<std::size_t>(y) +
                static_cast<std::size_t>(g.n.y()) * static_cast<std::size_t>(z));
  };
  if (base->policy == UnknownSpace::Occupied)
    for (int z = 0; z < g.n.z(); ++z)
      for (int y = 0; y < g.n.y(); ++y)
        for (int x = 0; x < g.n.x(); ++x)
          if (x == 0 || y == 0 || z == 0 || x == g.n.x() - 1 || y == g.n.y() - 1 ||
              z == g.n.z() - 1)
            occupied[idx(x, y, z)] = 0;
  for_leaf_cells(*tree, g, 1, [&](int x, int y, int z, bool) { occupied[idx(x, y, z)] = 0; });

  base->uniform = uniform_blocks();
  base->field = build_field(g, occupied, base->clamp_units, base->uniform, options.stop);
  occupied = {};
  if (!base->field) return tl::unexpected(std::string(kStopped));
  base->surface_words = surface_masks(g, *base->field);
  base->surface = base->surface_words.data();
  base->tree = std::make_shared<const EffectiveTree>(tree);

  FieldStats& st = base->stats;
  st.cells = g.n;
  st.blocks = base->field->blocks.size();
  std::vector<const Block*> seen;
  for (const auto& b : base->field->blocks) seen.push_back(b.get());
  std::sort(seen.begin(), seen.end());
  st.unique_blocks =
      static_cast<std::uint64_t>(std::unique(seen.begin(), seen.end()) - seen.begin());
  st.field_bytes = st.unique_blocks * sizeof(Block) + st.blocks * (sizeof(void*) * 3 + 8) +
                   base->surface_words.size() * sizeof(std::uint64_t);
  st.tree_bytes = tree->memoryUsage();
  st.max_distance = base->clamp_units * g.res / kUnitsPerCell;
  st.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return base;
}

World world_from_base(std::shared_ptr<const Base> base, const Vehicle& vehicle) {
  auto state = std::make_unique<World::State>();
  state->vehicle = vehicle;
  auto snap = std::make_shared<CollisionChecker::Snapshot>();
  snap->field = base->field;
  auto cover = std::make_shared<Cover>();
  cover->blocks.resize(base->field->blocks.size());
  snap->cover = std::move(cover);
  snap->base = std::move(base);
  state->current = std::move(snap);
  return WorldAccess::make(std::move(state));
}

}  // namespace detail

tl::expected<World, std::string> World::create(std::shared_ptr<const Map> map,
                                               const Vehicle& vehicle, WorldOptions options) {
  auto base = detail::build_base(std::move(map), vehicle, options);
  if (!base) return tl::unexpected(base.error());
  return detail::world_from_base(std::move(*base), vehicle);
}

CollisionChecker World::checker() const {
  std::shared_ptr<const CollisionChecker::Snapshot> snap;
  {
    std::lock_guard lock(state_->publish);
    snap = state_->current;
  }
  return CollisionChecker(std::move(snap), state_->vehicle);
}

namespace {

// `cover` with the cells `o` touches counted once more (`delta` 1) or once less (-1); counts the
// cell-against-obstacle tests into `tests`.
std::shared_ptr<const detail::Cover> recount(const Grid& g, const detail::Cover& cover,
                                             const Obstacle& o, int delta, std::uint64_t& tests) {
  auto out = std::make_shared<detail::Cover>(cover);
  Eigen::Vector3i lo, hi;
  detail::obstacle_cells(g, o, lo, hi);
  if ((lo.array() > hi.array()).any()) return out;
  constexpr int kSide = detail::kBlockSide;
  for (int bz = lo.z() >> detail::kBlockBits; bz <= hi.z() >> detail::kBlockBits; ++bz)
    for (int by = lo.y() >> detail::kBlockBits; by <= hi.y() >> detail::kBlockBits; ++by)
      for (int bx = lo.x() >> detail::kBlockBits; bx <= hi.x() >> detail::kBlockBits; ++bx) {
        auto& slot = out->blocks[static_cast<std::size_t>(g.block_index(bx, by, bz))];
        auto block = slot ? std::make_shared<detail::CoverBlock>(*slot)
                          : std::make_shared<detail::CoverBlock>();
        for (int z = std::max(lo.z(), bz * kSide); z <= std::min(hi.z(), bz * kSide + kSide - 1);
             ++z)
          for (int y = std::max(lo.y(), by * kSide); y <= std::min(hi.y(), by * kSide + kSide - 1);
               ++y)
            for (int x = std::max(lo.x(), bx * kSide);
                 x <= std::min(hi.x(), bx * kSide + kSide - 1); ++x) {
              ++tests;
              if (detail::obstacle_touches(g, o, x, y, z))
                (*block)[static_cast<std::size_t>(detail::Grid::cell_in_block(x, y, z))] +=
                    static_cast<std::uint32_t>(delta);
            }
        const bool empty = std::all_of(block->begin(), block->end(), [](auto n) { return n == 0; });
        slot = empty ? nullptr : std::move(block);
      }
  return out;
}

// The snapshot after `changed` was added (`delta` 1) or removed (-1): the cover recounted over
// the obstacle's cells, the field recomputed over the cells within its range of them (from a
// window one range wider), every other block shared with `old`. The work is the obstacle's
// footprint, whatever the number of obstacles.
std::shared_ptr<CollisionChecker::Snapshot> rebuild_around(
    const CollisionChecker::Snapshot& old, std::vector<detail::ObstacleEntry> obstacles,
    const Obstacle& changed, int delta) {
  const Base& base = *old.base;
  const Grid& g = base.grid;
  std::uint64_t cells = 0, tests = 0;
  auto cover = recount(g, *old.cover, changed, delta, tests);
  Eigen::Vector3i lo, hi;
  detail::obstacle_cells(g, changed, lo, hi);
  const int reach = base.clamp_units / detail::kUnitsPerCell + 2;
  lo = lo.array() - reach;
  hi = hi.array() + reach;
  const detail::Field& map_field = *base.field;
  const auto occupied = [&](int x, int y, int z) {
    ++cells;
    return map_field.at(g, x, y, z) == 0 || cover->covered(g, x, y, z);
  };
  auto snap = std::make_shared<CollisionChecker::Snapshot>();
  snap->base = old.base;
  snap->field = detail::update_field(g, *old.field, lo, hi, base.clamp_units, occupied);
  snap->obstacles = std::move(obstacles);
  snap->cover = std::move(cover);
  snap->updated_cells = old.updated_cells + cells;
  snap->obstacle_tests = old.obstacle_tests + tests;
  return snap;
}

}  // namespace

tl::expected<ObstacleId, std::string> World::add_obstacle(const Obstacle& o) {
  const bool valid =
      o.center.allFinite() &&
      (o.kind == Obstacle::Kind::Box ? (o.size.array() > 0.0).all() && o.size.allFinite()
                                     : o.radius > 0.0 && std::isfinite(o.radius));
  if (!valid)
    return tl::unexpected(std::string("an obstacle needs a finite centre and a positive size"));
  std::lock_guard write(state_->write);
  const auto old = state_->current;
  const Aabb inner = old->base->grid.inner;
  const Eigen::Vector3d half = o.kind == Obstacle::Kind::Box ? Eigen::Vector3d(o.size / 2.0)
                                                             : Eigen::Vector3d::Constant(o.radius);
  if (!inner.contains(Aabb{o.center - half, o.center + half}))
    return tl::unexpected(
        fmt::format("the obstacle at ({:.2f}, {:.2f}, {:.2f}) leaves the map's bounds",
                    o.center.x(), o.center.y(), o.center.z()));
  const ObstacleId id = state_->next_id++;
  auto obstacles = old->obstacles;
  obstacles.push_back(detail::ObstacleEntry{id, o, make_obstacle_object(o)});
  auto snap = rebuild_around(*old, std::move(obstacles), o, 1);
  std::lock_guard publish(state_->publish);
  state_->current = std::move(snap);
  return id;
}

tl::expected<void, std::string> World::remove_obstacle(ObstacleId id) {
  std::lock_guard write(state_->write);
  const auto old = state_->current;
  auto obstacles = old->obstacles;
  const auto it =
      std::find_if(obstacles.begin(), obstacles.end(), [&](const auto& e) { return e.id == id; });
  if (it == obstacles.end()) return tl::unexpected(fmt::format("no obstacle with id {}", id));
  const Obstacle removed = it->obstacle;
  obstacles.erase(it);
  auto snap = rebuild_around(*old, std::move(obstacles), removed, -1);
  std::lock_guard publish(state_->publish);
  state_->current = std::move(snap);
  return {};
}

}  // namespace manobra::world
