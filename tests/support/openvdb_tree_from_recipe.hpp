// Test support: a random tree recipe (random_tree.hpp) built into an OpenVDB tree of any
// configuration and value type. OpenVDB's headers: include only from tests that use OpenVDB.
#pragma once

#include <cstddef>

#include <openvdb/openvdb.h>

#include "support/random_tree.hpp"

namespace celldda::testing {

/// Builds the recipe into a tree of type TreeT: voxels on, then tiles (OpenVDB level depth - k
/// holds level k's blocks as tiles; a tile replaces the nodes below it), every third tile
/// inactive. Voxels are switched on in their leaf's mask, which every leaf type allows (point
/// leaves refuse setValueOn); the values do not matter to the queries.
template <class TreeT>
TreeT openvdb_tree_from(const TreeRecipe& recipe) {
  using LeafT = typename TreeT::LeafNodeType;
  constexpr int depth = static_cast<int>(TreeT::RootNodeType::LEVEL);
  TreeT tree;
  for (const Index3& v : recipe.voxels) {
    const ::openvdb::Coord xyz(v[0], v[1], v[2]);
    tree.touchLeaf(xyz)->getValueMask().setOn(LeafT::coordToOffset(xyz));
  }
  for (std::size_t i = 0; i < recipe.tiles.size(); ++i) {
    const auto& [k, v] = recipe.tiles[i];
    tree.addTile(static_cast<::openvdb::Index>(depth - k), ::openvdb::Coord(v[0], v[1], v[2]),
                 typename TreeT::ValueType(), i % 3 != 2);
  }
  return tree;
}

}  // namespace celldda::testing
