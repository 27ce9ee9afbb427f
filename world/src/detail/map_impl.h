// Map's private state: the OctoMap tree. Only world/src includes this.
#pragma once

#include <octomap/OcTree.h>

#include <memory>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/world/map.h"

namespace manobra::world {

struct Map::Impl {
  std::unique_ptr<octomap::OcTree> tree;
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
