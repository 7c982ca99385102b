// What every tree adapter needs and would otherwise write again (tree_view.hpp's concept): the
// bounds box of the top-level blocks, and the step from a runtime level k to the node types of
// level K at compile time. No tree library here.
#pragma once

#include <algorithm>
#include <cstdint>
#include <type_traits>

#include "celldda/ray.hpp"

namespace celldda::tree {

/// The inclusive voxel box of level-0 blocks (edge 2^log2), given by their origins one by one:
/// what a view's bounds() returns.
class BlockBounds {
 public:
  explicit BlockBounds(unsigned log2) : edge_(std::int64_t{1} << log2) {}

  /// Adds the block with this origin (its last voxel is inside int32: origins are multiples
  /// of the edge and the edge is at most 2^31).
  void include(const Index3& origin) {
    for (int a = 0; a < 3; ++a) {
      const auto top = static_cast<std::int32_t>(origin[a] + (edge_ - 1));
      lo_[a] = any_ ? std::min(lo_[a], origin[a]) : origin[a];
      hi_[a] = any_ ? std::max(hi_[a], top) : top;
    }
    any_ = true;
  }

  /// The box; false when no block was added.
  bool get(Index3& lo, Index3& hi) const {
    lo = lo_;
    hi = hi_;
    return any_;
  }

 private:
  std::int64_t edge_;
  Index3 lo_{};
  Index3 hi_{};
  bool any_ = false;
};

/// f(std::integral_constant<int, k>{}) for a runtime k in 0 .. Depth (the voxels at Depth):
/// how an adapter reaches the node types of level k.
template <int Depth, int K = 0, class F>
decltype(auto) at_level(int k, F&& f) {
  if constexpr (K < Depth) {
    if (k != K) return at_level<Depth, K + 1>(k, f);
  }
  return f(std::integral_constant<int, K>{});
}

}  // namespace celldda::tree
