// Map: loading, saving, statistics and queries over an octomap::OcTree.
#include "manobra/world/map.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "detail/map_impl.h"
#include "manobra/support/files.h"

namespace manobra::world {

Map::Map(double resolution) : impl_(std::make_unique<Impl>()) {
  impl_->tree = std::make_unique<octomap::OcTree>(resolution);
}
Map::Map(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Map::~Map() = default;
Map::Map(Map&&) noexcept = default;
Map& Map::operator=(Map&&) noexcept = default;

tl::expected<Map, MapError> Map::from_bytes(std::string_view bytes, const std::string& name) {
  auto tree = detail::read_oc_tree(bytes, name);
  if (!tree) return tl::unexpected(tree.error());
  auto impl = std::make_unique<Impl>();
  impl->tree = std::move(*tree);
  return Map(std::move(impl));
}

tl::expected<Map, MapError> Map::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    return tl::unexpected(MapError{name, "is a directory, not a map file"});
  auto bytes = support::read_file(file, kMaxFileBytes);
  if (!bytes) return tl::unexpected(MapError{name, bytes.error().message});
  return from_bytes(*bytes, name);
}

std::string Map::to_bytes(MapFormat format) const {
  // The headers OctoMap writes, written here because its writers print progress to stderr.
  const auto& t = impl_->get();
  std::ostringstream out(std::ios::binary);
  out << (format == MapFormat::Binary ? "# Octomap OcTree binary file\n"
                                      : "# Octomap OcTree file\n")
      << "# (feel free to add / change comments, but leave the first line as it is!)\n#\n";
  out << "id " << t.getTreeType() << "\nsize " << t.size() << "\nres " << t.getResolution()
      << "\ndata\n";
  if (format == MapFormat::Binary)
    t.writeBinaryData(out);
  else
    t.writeData(out);
  return out.str();
}

tl::expected<void, MapError> Map::save(const std::filesystem::path& file) const {
  const MapFormat format = file.extension() == ".ot" ? MapFormat::Full : MapFormat::Binary;
  const std::string bytes = to_bytes(format);
  // A temporary beside the file, renamed into place: a failed write keeps what was there.
  if (auto w = support::write_file_atomic(file, bytes); !w)
    return tl::unexpected(MapError{file.string(), w.error().message});
  return {};
}

const octomap::OcTree& Map::Impl::get() const {
  if (deferred) {
    std::call_once(deferred->once, [this] {
      auto read = deferred->read();
      if (read) {
        tree = std::move(*read);
      } else {
        deferred->error = read.error().text();
        tree = std::make_unique<octomap::OcTree>(deferred->resolution);
      }
    });
  }
  return *tree;
}

octomap::OcTree& Map::Impl::get_mut() {
  get();
  deferred.reset();
  return *tree;
}

double Map::resolution() const {
  if (impl_->deferred) return impl_->deferred->resolution;
  return impl_->tree->getResolution();
}

Aabb Map::bounds() const {
  if (impl_->deferred) return impl_->deferred->bounds;
  octomap::OcTreeKey lo, hi;
  const auto& t = impl_->get();
  if (!detail::leaf_key_bounds(t, lo, hi)) return Aabb{};
  const double r = t.getResolution();
  const Point a(t.keyToCoord(lo[0]), t.keyToCoord(lo[1]), t.keyToCoord(lo[2]));
  const Point b(t.keyToCoord(hi[0]), t.keyToCoord(hi[1]), t.keyToCoord(hi[2]));
  return Aabb{a.array() - r / 2, b.array() + r / 2};
}

MapStats Map::stats() const {
  const auto& t = impl_->get();
  MapStats s;
  s.resolution = t.getResolution();
  s.bounds = bounds();
  s.depth = t.getTreeDepth();
  s.nodes = t.size();
  s.memory_bytes = t.memoryUsage();
  std::uint64_t known = 0;
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) {
    (t.isNodeOccupied(*it) ? s.occupied_leaves : s.free_leaves) += 1;
    const std::uint64_t span = 1ULL << (s.depth - it.getDepth());
    known += span * span * span;
  }
  if (!s.bounds.empty()) {
    const Eigen::Vector3d n = (s.bounds.size() / s.resolution).array().round();
    s.total_voxels = static_cast<std::uint64_t>(n.x()) * static_cast<std::uint64_t>(n.y()) *
                     static_cast<std::uint64_t>(n.z());
  }
  s.unknown_voxels = s.total_voxels > known ? s.total_voxels - known : 0;
  return s;
}

Occupancy Map::occupancy(const Point& p) const {
  if (const auto* d = impl_->deferred.get()) {
    // The finest voxel's key as OctoMap computes it: floor(coordinate x (1 / resolution)) + 2^15.
    const double inv = 1.0 / d->resolution;
    std::size_t index = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
      const double k = std::floor(inv * p[a]);
      const auto s = static_cast<std::size_t>(a);
      if (!(k >= d->key0[s] - 32768.0 && k < d->key0[s] - 32768.0 + d->n[s]))
        return Occupancy::Unknown;
      index += stride * static_cast<std::size_t>(static_cast<int>(k) + 32768 - d->key0[s]);
      stride *= static_cast<std::size_t>(d->n[s]);
    }
    const int c = (d->classes[index >> 2] >> ((index & 3) * 2)) & 3;
    return c == 2 ? Occupancy::Occupied : c == 1 ? Occupancy::Free : Occupancy::Unknown;
  }
  const auto& t = *impl_->tree;
  octomap::OcTreeKey key;
  if (!t.coordToKeyChecked(p.x(), p.y(), p.z(), key)) return Occupancy::Unknown;
  const octomap::OcTreeNode* node = t.search(key);
  if (node == nullptr) return Occupancy::Unknown;
  return t.isNodeOccupied(node) ? Occupancy::Occupied : Occupancy::Free;
}

RayHit Map::cast_ray(const Point& origin, const Eigen::Vector3d& direction, double max_range,
                     UnknownSpace unknown) const {
  RayHit hit;
  const double norm = direction.norm();
  if (!(norm > 0.0) || !origin.allFinite() || !direction.allFinite()) return hit;
  const Eigen::Vector3d d = direction / norm;
  const Aabb box = bounds();
  double range = max_range;
  if (!(range > 0.0))
    range = box.empty() ? 0.0 : box.size().norm() + (box.center() - origin).norm();
  const auto& t = impl_->get();
  octomap::KeyRay ray;
  const Point end = origin + d * range;
  if (!t.computeRayKeys(octomap::point3d(origin.x(), origin.y(), origin.z()),
                        octomap::point3d(end.x(), end.y(), end.z()), ray)) {
    hit.point = end;
    hit.distance = range;
    return hit;
  }
  ray.addKey(t.coordToKey(end.x(), end.y(), end.z()));
  for (const auto& key : ray) {
    const octomap::OcTreeNode* node = t.search(key);
    const bool blocks =
        node == nullptr ? unknown == UnknownSpace::Occupied : t.isNodeOccupied(node);
    if (blocks) {
      const octomap::point3d c = t.keyToCoord(key);
      hit.hit = true;
      hit.point = Point(c.x(), c.y(), c.z());
      hit.distance = std::max(0.0, (hit.point - origin).dot(d));
      return hit;
    }
  }
  hit.point = end;
  hit.distance = range;
  return hit;
}

void Map::set_voxel(const Point& p, Occupancy value) {
  auto& t = impl_->get_mut();
  octomap::OcTreeKey key;
  if (!t.coordToKeyChecked(p.x(), p.y(), p.z(), key)) return;
  if (value == Occupancy::Unknown) return;  // voxels start unknown; knowledge is not erased
  const float v =
      value == Occupancy::Occupied ? t.getClampingThresMaxLog() : t.getClampingThresMinLog();
  t.setNodeValue(key, v, true);
}

void Map::set_box(const Aabb& box, Occupancy value) {
  if (box.empty()) return;
  const double r = resolution();
  const auto first = [&](double lo) { return std::ceil(lo / r - 0.5); };
  const auto last = [&](double hi) { return std::floor(hi / r - 0.5); };
  for (double i = first(box.min.x()); i <= last(box.max.x()); ++i)
    for (double j = first(box.min.y()); j <= last(box.max.y()); ++j)
      for (double k = first(box.min.z()); k <= last(box.max.z()); ++k)
        set_voxel(Point((i + 0.5) * r, (j + 0.5) * r, (k + 0.5) * r), value);
}

void Map::prune() {
  impl_->get_mut().updateInnerOccupancy();
  impl_->tree->prune();
}

}  // namespace manobra::world

namespace manobra::world::detail {

void TmpNode::settle() {
  if (!kids) return;
  const std::uint8_t first = kids[0].kind;
  bool same = first != 3;
  bool any = false;
  for (int i = 0; i < 8; ++i) {
    same = same && kids[i].kind == first;
    any = any || kids[i].kind != 0;
  }
  if (same || !any) {
    kind = any ? first : 0;
    kids.reset();
  } else {
    kind = 3;
  }
}

void emit_tmp(BuildTree& tree, octomap::OcTreeNode* node, TmpNode& tmp) {
  const float occ = tree.getClampingThresMaxLog(), free = tree.getClampingThresMinLog();
  if (!tmp.kids) {
    node->setLogOdds(tmp.kind == 2 ? occ : free);
    return;
  }
  for (unsigned i = 0; i < 8; ++i) {
    TmpNode& k = tmp.kids[i];
    if (k.kind == 0) continue;
    emit_tmp(tree, tree.createNodeChild(node, i), k);
  }
  tmp.kids.reset();
  node->setLogOdds(node->getMaxChildLogOdds());
}

namespace {

TmpNode from_grid(const std::vector<std::uint8_t>& cls, const Eigen::Vector3i& n, int span,
                  const std::array<int, 3>& corner) {
  TmpNode t;
  if (corner[0] >= n.x() || corner[1] >= n.y() || corner[2] >= n.z()) return t;
  if (span == 1) {
    t.kind = cls[static_cast<std::size_t>(corner[0]) +
                 static_cast<std::size_t>(n.x()) *
                     (static_cast<std::size_t>(corner[1]) +
                      static_cast<std::size_t>(n.y()) * static_cast<std::size_t>(corner[2]))];
    return t;
  }
  const int half = span / 2;
  t.kids = std::make_unique<TmpNode[]>(8);
  for (unsigned i = 0; i < 8; ++i)
    t.kids[i] = from_grid(cls, n, half,
                          {corner[0] + ((i & 1) ? half : 0), corner[1] + ((i & 2) ? half : 0),
                           corner[2] + ((i & 4) ? half : 0)});
  t.settle();
  return t;
}

}  // namespace

Map map_from_grid(double resolution, const Eigen::Vector3i& n,
                  const std::vector<std::uint8_t>& cls) {
  auto impl = std::make_unique<Map::Impl>();
  auto tree = std::make_unique<BuildTree>(resolution);
  int span = 1;
  while (span < n.maxCoeff()) span *= 2;
  TmpNode top = from_grid(cls, n, span, {0, 0, 0});
  if (top.kind != 0) {
    // The grid's voxel (0,0,0) is key 32768: the root's child 7 starts there, and child 0 of
    // every cube below it starts there again, down to the cube of `span` voxels.
    octomap::OcTreeNode* node = tree->make_root();
    std::vector<octomap::OcTreeNode*> path{node};
    for (int cube = 1 << 16; cube > span; cube /= 2) {
      node = tree->createNodeChild(node, cube == (1 << 16) ? 7 : 0);
      path.push_back(node);
    }
    emit_tmp(*tree, node, top);
    for (auto it = path.rbegin() + 1; it != path.rend(); ++it)
      (*it)->setLogOdds((*it)->getMaxChildLogOdds());
  }
  tree->finish();
  impl->tree = std::move(tree);
  return MapAccess::make(std::move(impl));
}

}  // namespace manobra::world::detail
