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
//   bool active_bounds(Index3& lo, Index3& hi) const;
//                                        an inclusive voxel box inside bounds() that holds every
//                                        active voxel (those of active tiles included); false
//                                        when there is none. Any such box gives the same
//                                        answers; a tight one lets the walk skip more
//   NodeState probe(int k, Handle parent, const Index3& origin, Handle& child) const;
//                                        for k < depth, the level-k block with origin `origin`
//                                        inside the node `parent` (root() for k = 0), setting
//                                        `child` when it is one; for k == depth, the voxel
//                                        `origin` inside the leaf `parent` (active or inactive)
// A view of a grid with scalar values (FloatGrid, DoubleGrid, level sets, integer grids) may
// also offer them; only the queries that need values (the zero crossing) ask for them:
//   using Value = ...;                  the scalar value type (float, double, an integer)
//   Value value(int k, Handle parent, const Index3& origin) const;
//                                        what probe(k, parent, origin, ...) addresses, when it
//                                        is not a child: for k < depth the tile's value (for an
//                                        absent block of the root, the background), for
//                                        k == depth the voxel's value, active or inactive
// Grids without one scalar value a voxel (MaskGrid, BoolGrid, Vec3fGrid, PointIndexGrid,
// PointDataGrid, NanoVDB's index grids) have no Value, and the zero crossing does not compile
// for them (a static_assert says why); every other query works on every view.
// Every call must be safe to make from many threads at once (read-only state).
#pragma once

#include <cstdint>
#include <type_traits>

#include "celldda/ray.hpp"

namespace celldda::tree {

/// Whether a tree view offers values (the optional part of the concept above).
template <class View, class = void>
struct has_values : std::false_type {};
template <class View>
struct has_values<View, std::void_t<typename View::Value>> : std::true_type {};
template <class View>
inline constexpr bool has_values_v = has_values<View>::value;

/// The value types a view may offer: arithmetic, not bool (a bool or a mask has no sign).
template <class V>
inline constexpr bool is_scalar_value_v = std::is_arithmetic_v<V> && !std::is_same_v<V, bool>;

/// The box a traversal clips the ray to.
enum class Clip : std::uint8_t {
  tree_bounds,    ///< the tree's bounds (view.bounds()): every block there is visited
  active_bounds,  ///< the active voxels' box (view.active_bounds()), inside the tree's bounds:
                  ///< the same active entries, fewer blocks visited
};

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
