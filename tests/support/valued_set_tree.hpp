// Test support: a SetTree (set_tree.hpp) with a scalar value for each tile and voxel, for the
// queries that read values (the zero crossing). Values are held by the exact key the view
// concept names, (level, block origin) or (depth, voxel), so a read at any other place gets
// the background: a walk that asks for a tile's value anywhere but at its origin is seen.
#pragma once

#include <array>
#include <map>
#include <utility>

#include "celldda/ray.hpp"
#include "support/set_tree.hpp"

namespace celldda::testing {

template <int Depth>
class ValuedSetTree : public SetTree<Depth> {
 public:
  using Value = float;
  using Handle = typename SetTree<Depth>::Handle;

  ValuedSetTree(std::array<unsigned, Depth> log2, float background)
      : SetTree<Depth>(log2), background_(background) {}

  /// The value of the tile at level k with this origin, or of the voxel (k == Depth).
  void set_value(int k, const Index3& origin, float value) { values_[{k, origin}] = value; }

  /// What probe(k, parent, origin) addresses: its value, else the background.
  float value(int k, Handle, const Index3& origin) const {
    const auto found = values_.find({k, origin});
    return found == values_.end() ? background_ : found->second;
  }

 private:
  float background_;
  std::map<std::pair<int, Index3>, float> values_;
};

}  // namespace celldda::testing
