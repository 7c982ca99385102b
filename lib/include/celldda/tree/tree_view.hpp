// The vocabulary of hierarchical traversal: what a tree must answer (the tree view concept),
// and what a traversal reports. No tree library here: adapters (OpenVDB, NanoVDB, a test's
// own tree) implement the concept.
//
// A tree view V is a read-only object with
//   static constexpr int depth;         levels of blocks above the voxels (OpenVDB's default
//                                        tree: 3, the root's children, internal nodes, leaves)
//   unsigned block_log2(int k) const;   log2 of the edge, in voxels, of a level-k block, for
//                                        k = 0 (the top) .. depth - 1, strictly decreasing and
//                                        at most 31 (OpenVDB's default: 12, 7, 3)
//   using Handle = ...;                 a small copyable reference to one node
//   Handle root() const;                the node that holds the level-0 blocks
//   bool bounds(Index3& lo, Index3& hi) const;
//                                        an inclusive voxel box that holds every level-0 block
//                                        that is a child or an active tile; false when none is
//   NodeState probe(int k, Handle parent, const Index3& origin, Handle& child) const;
//                                        for k < depth, the level-k block with origin `origin`
//                                        inside the node `parent` (root() for k = 0), setting
//                                        `child` when it is one; for k == depth, the voxel
//                                        `origin` inside the leaf `parent` (active or inactive)
// Every call must be safe to make from many threads at once (read-only state).
#pragma once

#include <cstdint>

#include "celldda/ray.hpp"

namespace celldda::tree {

/// What a tree holds at a block or voxel.
enum class NodeState : std::uint8_t {
  inactive,  ///< an inactive tile, an absent child, an inactive voxel: nothing to visit
  active,    ///< an active tile (a block of active voxels) or an active voxel
  child,     ///< a child node: the traversal descends into it
};

/// How a traversal reports active tiles.
enum class Tiles : std::uint8_t {
  expanded,  ///< as the active voxels they hold, one entry each
  whole,     ///< as one entry, with the tile's level
};

/// An active voxel (level 0) or, with Tiles::whole, an active tile (level = log2 of its edge,
/// ijk its origin), and the exact times the ray is in it (contract section 4's rounding).
template <class T>
struct ActiveEntry {
  Index3 ijk{};
  T t_enter = 0;
  T t_exit = 0;
  unsigned level = 0;
};

/// A maximal time interval the ray spends in active space: from the entry time of an active
/// entry whose predecessor in the flat voxel list is inactive (or absent) to the exit time of
/// the last active entry before the next inactive one.
template <class T>
struct Span {
  T t_enter = 0;
  T t_exit = 0;
};

/// A block the traversal examined at one tree level: its origin, level (log2 of its edge),
/// times and what the tree holds there.
template <class T>
struct NodeVisit {
  Index3 origin{};
  T t_enter = 0;
  T t_exit = 0;
  unsigned level = 0;
  NodeState state = NodeState::inactive;
};

}  // namespace celldda::tree
