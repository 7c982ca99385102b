// An OpenVDB tree as a celldda tree view (celldda/tree/tree_view.hpp): any tree configuration
// (the block sizes come from the tree's own node types, its NodeChain, never a fixed 5-4-3)
// and any value type (FloatGrid, DoubleGrid, BoolGrid, MaskGrid, Vec3fGrid, PointIndexGrid,
// PointDataGrid, level sets). Index-space rays only: the grid's transform is not applied.
// A tree of scalar values (float, double, integers; not bool) also offers them (Value,
// value()), which the zero crossing needs.
//
// The view reads the tree and never writes it, keeps no cache and holds no ValueAccessor:
// each traversal's node pointers, in its own stack, are its accessor state, so one view serves
// any number of threads at once while nobody modifies the grid.
#pragma once

#include <array>
#include <cstdint>
#include <type_traits>

#include <openvdb/openvdb.h>

#include "celldda/ray.hpp"
#include "celldda/tree/tree_queries.hpp"
#include "celldda/tree/tree_view.hpp"
#include "celldda/tree/view_support.hpp"
#include "celldda/tree/zero_crossing.hpp"

namespace celldda::vdb {

namespace detail {

// Value, for the trees whose values are scalars only (tree_view.hpp's optional part).
template <class ValueT, bool = tree::is_scalar_value_v<ValueT>>
struct ValueTypeOf {};
template <class ValueT>
struct ValueTypeOf<ValueT, true> {
  /// The tree's scalar value type.
  using Value = ValueT;
};

}  // namespace detail

/// The tree view of an OpenVDB tree of type TreeT. The tree must outlive the view and must not
/// change while queries run.
template <class TreeT>
class TreeView : public detail::ValueTypeOf<typename TreeT::ValueType> {
  using RootT = typename TreeT::RootNodeType;
  // Leaf first, root last: NodeChain::Get<0> is the leaf, Get<RootT::LEVEL> the root.
  using NodeChain = typename RootT::NodeChainType;
  static_assert(RootT::ChildNodeType::TOTAL <= max_level,
                "the root's children must be blocks of at most 2^31 voxels (int32 coordinates)");

 public:
  /// Levels of blocks: the root's children (k = 0) down to the leaves (k = depth - 1).
  static constexpr int depth = static_cast<int>(RootT::LEVEL);
  /// A node of the tree: the root, an internal node or a leaf, by level.
  using Handle = const void*;

  /// Reads the root's table for the bounds, and every node once for the active voxels' box.
  explicit TreeView(const TreeT& tree) : root_(tree.root()) {
    fill_log2<0>();
    const auto include = [&](const ::openvdb::Coord& o) {
      bounds_.include_block(Index3{o[0], o[1], o[2]}, RootT::ChildNodeType::TOTAL);
    };
    for (auto child = root_.cbeginChildOn(); child; ++child) include(child->origin());
    for (auto tile = root_.cbeginValueOn(); tile; ++tile) include(tile.getCoord());
    ::openvdb::CoordBBox active;  // active tiles whole, leaves by their active voxels
    if (tree.evalActiveVoxelBoundingBox(active)) {
      const ::openvdb::Coord& lo = active.min();
      const ::openvdb::Coord& hi = active.max();
      active_bounds_.include(Index3{lo[0], lo[1], lo[2]}, Index3{hi[0], hi[1], hi[2]});
    }
  }

  unsigned block_log2(int k) const { return log2_[k]; }
  Handle root() const { return &root_; }
  bool bounds(Index3& lo, Index3& hi) const { return bounds_.get(lo, hi); }
  bool active_bounds(Index3& lo, Index3& hi) const { return active_bounds_.get(lo, hi); }

  tree::NodeState probe(int k, Handle parent, const Index3& origin, Handle& child) const {
    const ::openvdb::Coord xyz(origin[0], origin[1], origin[2]);
    return tree::at_level<depth>(k, [&](auto level) { return probe_at<decltype(level)::value>(parent, xyz, child); });
  }

  /// The value of what probe(k, parent, origin, ...) addresses when it is not a child: a
  /// tile's value (the background for an absent root block) or a voxel's. Scalar trees only.
  template <class V = typename TreeT::ValueType, std::enable_if_t<tree::is_scalar_value_v<V>, int> = 0>
  V value(int k, Handle parent, const Index3& origin) const {
    const ::openvdb::Coord xyz(origin[0], origin[1], origin[2]);
    return tree::at_level<depth>(k, [&](auto level) { return value_at<decltype(level)::value>(parent, xyz); });
  }

 private:
  // Level k's blocks are the nodes of chain index depth - 1 - k; its TOTAL is their log2 edge.
  template <int K>
  void fill_log2() {
    if constexpr (K < depth) {
      log2_[K] = NodeChain::template Get<depth - 1 - K>::TOTAL;
      fill_log2<K + 1>();
    }
  }

  template <int K>
  tree::NodeState probe_at(Handle parent, const ::openvdb::Coord& xyz, Handle& child) const {
    if constexpr (K == depth) {  // a voxel of a leaf
      using LeafT = typename NodeChain::template Get<0>;
      return static_cast<const LeafT*>(parent)->isValueOn(xyz) ? tree::NodeState::active
                                                               : tree::NodeState::inactive;
    } else if constexpr (K == 0) {  // a block of the root's table
      using ChildT = typename RootT::ChildNodeType;
      if (const ChildT* node = root_.template probeConstNode<ChildT>(xyz)) {
        child = node;
        return tree::NodeState::child;
      }
      return root_.isValueOn(xyz) ? tree::NodeState::active : tree::NodeState::inactive;
    } else {  // a block of an internal node: its child and value masks say which
      using ParentT = typename NodeChain::template Get<depth - K>;
      const auto* node = static_cast<const ParentT*>(parent);
      const ::openvdb::Index n = ParentT::coordToOffset(xyz);
      if (node->isChildMaskOn(n)) {
        child = node->getTable()[n].getChild();
        return tree::NodeState::child;
      }
      return node->isValueMaskOn(n) ? tree::NodeState::active : tree::NodeState::inactive;
    }
  }

  template <int K>
  typename TreeT::ValueType value_at(Handle parent, const ::openvdb::Coord& xyz) const {
    if constexpr (K == depth) {  // a voxel of a leaf
      using LeafT = typename NodeChain::template Get<0>;
      return static_cast<const LeafT*>(parent)->getValue(xyz);
    } else if constexpr (K == 0) {  // a root tile, or the background where the table has none
      return root_.getValue(xyz);
    } else {  // a tile of an internal node
      using ParentT = typename NodeChain::template Get<depth - K>;
      const auto* node = static_cast<const ParentT*>(parent);
      return node->getTable()[ParentT::coordToOffset(xyz)].getValue();
    }
  }

  const RootT& root_;
  std::array<unsigned, depth> log2_{};
  tree::VoxelBox bounds_;         // the root's children and active tiles
  tree::VoxelBox active_bounds_;  // the active voxels
};

/// The view of a grid's tree (the grid must outlive it).
template <class GridT>
TreeView<typename GridT::TreeType> view_of(const GridT& grid) {
  return TreeView<typename GridT::TreeType>(grid.tree());
}

}  // namespace celldda::vdb
