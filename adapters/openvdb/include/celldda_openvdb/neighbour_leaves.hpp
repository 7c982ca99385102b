// The leaves around one spot of a tree, each looked up once while the spot stays near: what the
// PointDataGrid cursor finds its cells' leaves and bound attribute handles through
// (point_data_hits.hpp). A step of the point walk looks into a slab of cells 2k + 1 wide (k
// the reach, celldda/points/grown_cells.hpp) that often straddles a leaf face; with one cached
// leaf, every change of leaf would search the bound handles again.
//
// The cache is direct-mapped: eight slots, one per parity of the leaf's position on the three
// axes. Two leaves adjacent on an axis differ in parity there, so any 2 x 2 x 2 block of
// leaves (all that a slab of at most DIM + 1 cells per axis can touch) fills eight different
// slots and never evicts itself. Leaves absent from the tree are cached too. A wider slab only
// makes more lookups; a slot always holds the leaf its origin names, so the answers never
// depend on the cache.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include <openvdb/openvdb.h>
#include <openvdb/tree/ValueAccessor.h>

namespace celldda::vdb {

/// For each voxel looked up, a value `resolve(leaf)` derives from the leaf that holds it (or
/// from nullptr where the tree has none), computed once per leaf while it stays cached. One
/// per query: not thread-safe, while the tree it reads stays read-only.
template <class TreeT, class Value>
class NeighbourLeaves {
 public:
  using Leaf = typename TreeT::LeafNodeType;
  // The empty slots' origin, INT32_MAX, is odd: no leaf of two or more voxels a side has it.
  static_assert(Leaf::LOG2DIM >= 1, "leaves of one voxel would need another empty mark");

  explicit NeighbourLeaves(const TreeT& tree) : accessor_(tree) {}

  /// The value for the leaf that holds voxel `ijk`; resolve(const Leaf*) makes it when the
  /// slot holds another leaf.
  template <class Resolve>
  const Value& at(const ::openvdb::Coord& ijk, Resolve&& resolve) {
    constexpr std::int32_t dim = static_cast<std::int32_t>(Leaf::DIM);
    constexpr int log2dim = static_cast<int>(Leaf::LOG2DIM);
    const ::openvdb::Coord origin = ijk & ~(dim - 1);
    const unsigned slot = static_cast<unsigned>((ijk[0] >> log2dim) & 1) |
                          static_cast<unsigned>((ijk[1] >> log2dim) & 1) << 1 |
                          static_cast<unsigned>((ijk[2] >> log2dim) & 1) << 2;
    Slot& s = slots_[slot];
    if (s.origin != origin) {
      s.origin = origin;
      s.value = resolve(accessor_.probeConstLeaf(ijk));
    }
    return s.value;
  }

 private:
  struct Slot {
    ::openvdb::Coord origin{std::numeric_limits<std::int32_t>::max()};
    Value value{};
  };
  std::array<Slot, 8> slots_{};
  ::openvdb::tree::ValueAccessor<const TreeT, /*IsSafe=*/false> accessor_;
};

}  // namespace celldda::vdb
