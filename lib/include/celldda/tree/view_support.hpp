// What every tree adapter needs and would otherwise write again (tree_view.hpp's concept): the
// voxel boxes of its bounds and of its active voxels, and the step from a runtime level k to
// the node types of level K at compile time. No tree library here.
#pragma once

#include <algorithm>
#include <cstdint>
#include <type_traits>

#include "celldda/ray.hpp"

namespace celldda::tree {

/// An inclusive voxel box grown by voxels and blocks one by one: what a view's bounds() and
/// active_bounds() return.
class VoxelBox {
 public:
  /// Adds the voxels lo .. hi (inclusive).
  void include(const Index3& lo, const Index3& hi) {
    for (int a = 0; a < 3; ++a) {
      lo_[a] = any_ ? std::min(lo_[a], lo[a]) : lo[a];
      hi_[a] = any_ ? std::max(hi_[a], hi[a]) : hi[a];
    }
    any_ = true;
  }

  /// Adds the block of edge 2^log2 with this origin (its last voxel is inside int32: origins
  /// are multiples of the edge and the edge is at most 2^31).
  void include_block(const Index3& origin, unsigned log2) {
    const std::int64_t last = (std::int64_t{1} << log2) - 1;
    Index3 top{};
    for (int a = 0; a < 3; ++a) top[a] = static_cast<std::int32_t>(origin[a] + last);
    include(origin, top);
  }

  /// Whether the box holds every voxel of lo .. hi (false for an empty box).
  bool holds(const Index3& lo, const Index3& hi) const {
    for (int a = 0; a < 3; ++a)
      if (!any_ || lo[a] < lo_[a] || hi[a] > hi_[a]) return false;
    return true;
  }

  /// The box; false when nothing was added.
  bool get(Index3& lo, Index3& hi) const {
    lo = lo_;
    hi = hi_;
    return any_;
  }

 private:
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
