// Test support: a sparse tree held in ordered sets, behind the tree view concept
// (celldda/tree/tree_view.hpp), with any block sizes, and the plain questions a reference asks
// of it (is this voxel active? is this block a child?), answered from the sets, not by walking.
#pragma once

#include <array>
#include <cstdint>
#include <set>

#include "celldda/ray.hpp"
#include "celldda/tree/tree_view.hpp"
#include "celldda/tree/view_support.hpp"
#include "celldda/validate.hpp"

namespace celldda::testing {

/// A tree with `Depth` levels of blocks of edges 2^log2[k]: child blocks per level (each
/// inside a child of the level above), active tiles per level (not children, inside a child
/// of the level above), active voxels (inside leaves).
template <int Depth>
class SetTree {
 public:
  static constexpr int depth = Depth;
  using Handle = int;  // the sets answer every probe: no node to hold

  explicit SetTree(std::array<unsigned, Depth> log2) : log2_(log2) {}

  unsigned block_log2(int k) const { return log2_[k]; }
  Handle root() const { return 0; }

  bool bounds(Index3& lo, Index3& hi) const {
    tree::VoxelBox box;
    for (const auto* blocks : {&children_[0], &tiles_[0]})
      for (const Index3& b : *blocks) box.include_block(b, log2_[0]);
    return box.get(lo, hi);
  }

  // Every tile and voxel added lies inside a child of every level above it (add_tile and
  // add_voxel see to it), hence is active: the box of them all holds the active voxels, no more.
  bool active_bounds(Index3& lo, Index3& hi) const {
    tree::VoxelBox box;
    for (int k = 0; k < Depth; ++k)
      for (const Index3& b : tiles_[k]) box.include_block(b, log2_[k]);
    for (const Index3& v : voxels_) box.include(v, v);
    return box.get(lo, hi);
  }

  tree::NodeState probe(int k, Handle, const Index3& origin, Handle&) const {
    if (k == Depth) return voxels_.count(origin) ? tree::NodeState::active : tree::NodeState::inactive;
    if (tiles_[k].count(origin)) return tree::NodeState::active;
    if (children_[k].count(origin)) return tree::NodeState::child;
    return tree::NodeState::inactive;
  }

  /// The block origin of level k holding voxel v.
  Index3 block(int k, const Index3& v) const {
    Index3 b{};
    for (int a = 0; a < 3; ++a)
      b[a] = static_cast<std::int32_t>(block_of(v[a], log2_[k]) * (std::int64_t{1} << log2_[k]));
    return b;
  }

  /// Adds an active voxel and the children down to its leaf.
  void add_voxel(const Index3& v) {
    for (int k = 0; k < Depth; ++k) children_[k].insert(block(k, v));
    voxels_.insert(v);
  }

  /// Adds an active tile at level k holding voxel v, when its block is no child and its parent
  /// is one (or it is at the top); false otherwise.
  bool add_tile(int k, const Index3& v) {
    const Index3 b = block(k, v);
    if (children_[k].count(b) || (k > 0 && !children_[k - 1].count(block(k - 1, v)))) return false;
    tiles_[k].insert(b);
    return true;
  }

  /// Whether voxel v is active: in an active tile whose ancestors are children, or an active
  /// voxel.
  bool is_active(const Index3& v) const {
    for (int k = 0; k < Depth; ++k) {
      if (tiles_[k].count(block(k, v))) return true;
      if (!children_[k].count(block(k, v))) return false;
    }
    return voxels_.count(v) > 0;
  }

  /// Whether the level-k block holding v is a child, an active tile or neither.
  tree::NodeState state(int k, const Index3& v) const {
    Handle unused = 0;
    return probe(k, 0, block(k, v), unused);
  }

  /// Whether the level-k block holding v is examined by a walk: its parent is a child.
  bool reachable(int k, const Index3& v) const {
    return k == 0 || children_[k - 1].count(block(k - 1, v)) > 0;
  }

  /// The origins of the level-k blocks that are children (k = Depth - 1: the leaves).
  const std::set<Index3>& children(int k) const { return children_[k]; }

  /// The origins of the level-k blocks that are active tiles.
  const std::set<Index3>& tiles(int k) const { return tiles_[k]; }

 private:
  std::array<unsigned, Depth> log2_;
  std::array<std::set<Index3>, Depth> children_;
  std::array<std::set<Index3>, Depth> tiles_;
  std::set<Index3> voxels_;
};

}  // namespace celldda::testing
