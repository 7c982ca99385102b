// A NanoVDB tree as a celldda tree view (celldda/tree/tree_view.hpp): any build type a
// nanovdb::NanoGrid<BuildT> takes (float, double, Vec3f, ValueMask, bool, Fp4 .. FpN, ...).
// The block sizes come from the tree's own node types (each node's TOTAL), never a fixed 5-4-3.
// Index-space rays only: the grid's map is not applied. A tree of scalar values (float,
// double, integers, and the quantized Fp4 .. FpN, read as float; not bool, ValueMask or the
// index grids) also offers them (Value, value()), which the zero crossing needs.
//
// Root tiles and internal-node tiles are read as the OpenVDB adapter reads them: an active tile
// is a block of active voxels, an inactive tile or an absent child is nothing to visit. The
// view reads the grid and never writes it, keeps no cache and holds no ReadAccessor: each
// traversal's node pointers, in its own stack, are its accessor state, so one view serves any
// number of threads at once.
#pragma once

#include <array>
#include <cstdint>
#include <type_traits>

#include <nanovdb/NanoVDB.h>

#include "celldda/ray.hpp"
#include "celldda/tree/tree_queries.hpp"
#include "celldda/tree/tree_view.hpp"
#include "celldda/tree/view_support.hpp"
#include "celldda/tree/zero_crossing.hpp"

namespace celldda::nano {

namespace detail {

// The node type K levels below Node (Node itself for K = 0).
template <class Node, int K>
struct Below {
  using type = typename Below<typename Node::ChildNodeType, K - 1>::type;
};
template <class Node>
struct Below<Node, 0> {
  using type = Node;
};

// Value, for the trees whose values are scalars only (tree_view.hpp's optional part); an
// index grid's values are offsets into arrays, no samples.
template <class BuildT, class ValueT,
          bool = tree::is_scalar_value_v<ValueT> && !std::is_same_v<BuildT, ::nanovdb::ValueIndex>>
struct ValueTypeOf {};
template <class BuildT, class ValueT>
struct ValueTypeOf<BuildT, ValueT, true> {
  /// The tree's scalar value type.
  using Value = ValueT;
};

}  // namespace detail

/// The tree view of a NanoVDB tree of type TreeT (nanovdb::NanoTree<BuildT>). The tree must
/// outlive the view and must not change while queries run.
template <class TreeT>
class TreeView : public detail::ValueTypeOf<typename TreeT::BuildType, typename TreeT::ValueType> {
  using RootT = typename TreeT::RootType;
  template <int K>
  using BlockT = typename detail::Below<typename RootT::ChildNodeType, K>::type;  // level k's nodes
  static_assert(RootT::ChildNodeType::TOTAL <= max_level,
                "the root's children must be blocks of at most 2^31 voxels (int32 coordinates)");

 public:
  /// Levels of blocks: the root's children (k = 0) down to the leaves (k = depth - 1).
  static constexpr int depth = static_cast<int>(RootT::LEVEL);
  /// A node of the tree: the root, an internal node or a leaf, by level.
  using Handle = const void*;

  /// Reads the root's table for the bounds, and every node once for the active voxels' box.
  /// The grid's own bounding boxes are not read: a grid built without stats has none.
  explicit TreeView(const TreeT& tree) : root_(tree.root()) {
    fill_log2<0>();
    // The root's table, children and tiles alike; its iterators' getOrigin() returns nothing
    // in NanoVDB 32.4, so the tiles are read from the table itself.
    const auto* data = root_.data();
    for (std::uint32_t n = 0; n < root_.tileCount(); ++n) {
      const auto* tile = data->tile(n);
      if (!tile->isChild() && !tile->isActive()) continue;
      const Index3 origin = index_of(tile->origin());
      bounds_.include_block(origin, RootT::ChildNodeType::TOTAL);
      if (tile->isChild()) {
        include_active(*data->getChild(tile));
      } else {
        active_bounds_.include_block(origin, RootT::ChildNodeType::TOTAL);
      }
    }
  }

  unsigned block_log2(int k) const { return log2_[k]; }
  Handle root() const { return &root_; }
  bool bounds(Index3& lo, Index3& hi) const { return bounds_.get(lo, hi); }
  bool active_bounds(Index3& lo, Index3& hi) const { return active_bounds_.get(lo, hi); }

  tree::NodeState probe(int k, Handle parent, const Index3& origin, Handle& child) const {
    const ::nanovdb::Coord ijk(origin[0], origin[1], origin[2]);
    return tree::at_level<depth>(k, [&](auto level) { return probe_at<decltype(level)::value>(parent, ijk, child); });
  }

  /// The value of what probe(k, parent, origin, ...) addresses when it is not a child: a
  /// tile's value (the background for an absent root block) or a voxel's. Scalar trees only.
  template <class V = typename TreeT::ValueType,
            std::enable_if_t<std::is_same_v<typename detail::ValueTypeOf<typename TreeT::BuildType, V>::Value, V>, int> = 0>
  V value(int k, Handle parent, const Index3& origin) const {
    const ::nanovdb::Coord ijk(origin[0], origin[1], origin[2]);
    return tree::at_level<depth>(k, [&](auto level) { return value_at<decltype(level)::value>(parent, ijk); });
  }

 private:
  template <int K>
  void fill_log2() {
    if constexpr (K < depth) {
      log2_[K] = BlockT<K>::TOTAL;
      fill_log2<K + 1>();
    }
  }

  static Index3 index_of(const ::nanovdb::Coord& c) { return Index3{c[0], c[1], c[2]}; }

  // Adds a node's active voxels to active_bounds_: an internal node's active tiles whole and
  // its children's, a leaf's active voxels (none of it read when the box already holds it).
  template <class NodeT>
  void include_active(const NodeT& node) {
    if constexpr (NodeT::LEVEL == 0) {
      const Index3 origin = index_of(node.origin());
      const Index3 top = index_of(node.origin().offsetBy(NodeT::DIM - 1));
      if (active_bounds_.holds(origin, top)) return;
      for (auto on = node.valueMask().beginOn(); on; ++on) {
        const Index3 voxel = index_of(node.offsetToGlobalCoord(*on));
        active_bounds_.include(voxel, voxel);
      }
    } else {
      using ChildT = typename NodeT::ChildNodeType;
      for (auto on = node.valueMask().beginOn(); on; ++on)  // a child's value bit is not a tile
        if (!node.childMask().isOn(*on))
          active_bounds_.include_block(index_of(node.offsetToGlobalCoord(*on)), ChildT::TOTAL);
      for (auto on = node.childMask().beginOn(); on; ++on) include_active(*node.data()->getChild(*on));
    }
  }

  template <int K>
  tree::NodeState probe_at(Handle parent, const ::nanovdb::Coord& ijk, Handle& child) const {
    if constexpr (K == depth) {  // a voxel of a leaf
      return static_cast<const BlockT<depth - 1>*>(parent)->isActive(ijk) ? tree::NodeState::active
                                                                           : tree::NodeState::inactive;
    } else if constexpr (K == 0) {  // a block of the root's table
      const auto* tile = root_.probeTile(ijk);
      if (tile == nullptr) return tree::NodeState::inactive;
      if (tile->isChild()) {
        child = root_.data()->getChild(tile);
        return tree::NodeState::child;
      }
      return tile->isActive() ? tree::NodeState::active : tree::NodeState::inactive;
    } else {  // a block of an internal node: its child and value masks say which
      const auto* node = static_cast<const BlockT<K - 1>*>(parent);
      const std::uint32_t n = BlockT<K - 1>::CoordToOffset(ijk);
      if (node->childMask().isOn(n)) {
        child = node->data()->getChild(n);
        return tree::NodeState::child;
      }
      return node->valueMask().isOn(n) ? tree::NodeState::active : tree::NodeState::inactive;
    }
  }

  template <int K>
  typename TreeT::ValueType value_at(Handle parent, const ::nanovdb::Coord& ijk) const {
    if constexpr (K == depth) {  // a voxel of a leaf
      return static_cast<const BlockT<depth - 1>*>(parent)->getValue(ijk);
    } else if constexpr (K == 0) {  // a root tile, or the background where the table has none
      const auto* tile = root_.probeTile(ijk);
      return tile == nullptr ? root_.background() : tile->value;
    } else {  // a tile of an internal node
      const auto* node = static_cast<const BlockT<K - 1>*>(parent);
      return node->data()->getValue(BlockT<K - 1>::CoordToOffset(ijk));
    }
  }

  const RootT& root_;
  std::array<unsigned, depth> log2_{};
  tree::VoxelBox bounds_;         // the root's children and active tiles
  tree::VoxelBox active_bounds_;  // the active voxels
};

/// The view of a grid's tree (the grid must outlive it).
template <class TreeT>
TreeView<TreeT> view_of(const ::nanovdb::Grid<TreeT>& grid) {
  return TreeView<TreeT>(grid.tree());
}

}  // namespace celldda::nano
