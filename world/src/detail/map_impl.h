// Map's private state: the OctoMap tree. Only world/src includes this.
#pragma once

#include <octomap/OcTree.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/world/map.h"

namespace manobra::world {

/// The tree, or (a map opened from a prepared world) the file it is read from when first needed.
/// A deferred map answers resolution(), bounds() and occupancy() from what the prepared world
/// holds; anything else reads the tree, once (thread-safe).
struct Map::Impl {
  mutable std::unique_ptr<octomap::OcTree> tree;

  struct Deferred {
    double resolution = 0.0;
    Aabb bounds;
    /// occupancy(p) without the tree: finest voxel classes (0 unknown, 1 free, 2 occupied), two
    /// bits each (four a byte, the first in the low bits), over keys [key0, key0 + n), x
    /// fastest, kept alive by `owner`.
    std::array<int, 3> key0{};
    std::array<int, 3> n{};
    const std::uint8_t* classes = nullptr;
    std::shared_ptr<const void> owner;
    /// Reads the tree; an error when the file cannot be read or is no longer the same map.
    std::function<tl::expected<std::unique_ptr<octomap::OcTree>, MapError>()> read;
    std::once_flag once;
    std::string error;  ///< why read() failed (the tree is then empty: everything unknown)
  };
  std::unique_ptr<Deferred> deferred;

  /// The tree, read first when deferred.
  const octomap::OcTree& get() const;
  /// The same for the mutating members: the deferred answers are dropped once read.
  octomap::OcTree& get_mut();
};

namespace detail {

/// The one way into a Map's private state (Map befriends it; only world/src includes this).
struct MapAccess {
  static const Map::Impl& impl(const Map& map) { return *map.impl_; }
  static Map make(std::unique_ptr<Map::Impl> impl) { return Map(std::move(impl)); }
};

/// A map's OctoMap-side state.
inline const Map::Impl& map_impl(const Map& map) {
  return MapAccess::impl(map);
}

/// An OcTree filled node by node (OctoMap keeps the root protected).
struct BuildTree : octomap::OcTree {
  using octomap::OcTree::OcTree;
  octomap::OcTreeNode* make_root() {
    if (root == nullptr) root = new octomap::OcTreeNode();
    return root;
  }
  void finish() {
    tree_size = calcNumNodes();
    size_changed = true;
  }
};

/// A tree built in memory first, so that only nodes that stay are ever given to OctoMap (its
/// deleteNodeChild cannot remove a node that once had children).
struct TmpNode {
  std::uint8_t kind = 0;  // 0 nothing known, 1 free leaf, 2 occupied leaf, 3 inner
  std::unique_ptr<TmpNode[]> kids;
  /// Collapses eight uniform leaf children into one leaf, or no children into nothing.
  void settle();
};

/// Moves `tmp`'s children under `node` of `tree`, freeing `tmp` as it goes (depth <= 16).
void emit_tmp(BuildTree& tree, octomap::OcTreeNode* node, TmpNode& tmp);

/// Validates an OctoMap file held in memory and builds its tree; never lets OctoMap read
/// unchecked bytes. Errors name `name`.
tl::expected<std::unique_ptr<octomap::OcTree>, MapError> read_oc_tree(std::string_view bytes,
                                                                      const std::string& name);

/// Inclusive key range of the finest voxels a tree's leaves cover; false for an empty tree.
bool leaf_key_bounds(const octomap::OcTree& tree, octomap::OcTreeKey& lo, octomap::OcTreeKey& hi);

}  // namespace detail
}  // namespace manobra::world

namespace manobra::world::detail {

/// Builds a Map from a dense grid of voxel classes (0 unknown, 1 free, 2 occupied), x fastest,
/// whose voxel (0,0,0) has its corner at the map's origin. Pruned as it is built.
Map map_from_grid(double resolution, const Eigen::Vector3i& n,
                  const std::vector<std::uint8_t>& cls);

}  // namespace manobra::world::detail
