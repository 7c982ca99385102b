// Test support: where the adapter tests' random trees lie (near the origin, far apart, near
// both ends of int32) and the recipe of one such tree (random_tree.hpp: three clusters of 150
// voxels, two tile attempts per level), shared by the OpenVDB and NanoVDB tests so that both
// draw the same trees from the same seed.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "celldda/ray.hpp"
#include "support/random_tree.hpp"

namespace celldda::testing {

/// Cluster centres are drawn within `anchor_spread` voxels (per axis) of one of `anchors`.
struct TreeLayout {
  const char* name;
  std::vector<Index3> anchors;
  int anchor_spread;
};

inline const TreeLayout near_origin_layout{"near_origin", {{0, 0, 0}, {-200, 100, -50}}, 300};
inline const TreeLayout far_apart_layout{
    "far_apart", {{0, 0, 0}, {1 << 16, -(1 << 16), 1 << 15}, {-(1 << 14), 1 << 16, -(1 << 16)}}, 40};
inline const TreeLayout int32_ends_layout{
    "int32_ends",
    {{INT32_MAX - 60, INT32_MAX - 60, INT32_MAX - 60},
     {INT32_MIN + 60, INT32_MIN + 60, INT32_MIN + 60},
     {INT32_MAX - 60, INT32_MIN + 60, 0}},
    40};

/// A tree's recipe in `layout`: three clusters of 150 voxels within 3 of their centres, two
/// tile attempts per level within `tile_radius[k]` voxels of a centre; centres kept 8 voxels
/// inside int32.
template <int Depth>
TreeRecipe recipe_in(std::mt19937_64& random, const TreeLayout& layout,
                     const std::array<int, Depth>& tile_radius) {
  return random_tree<Depth>(random, 3, 150, 3, 2, tile_radius, [&](auto& r) {
    std::uniform_int_distribution<std::size_t> which(0, layout.anchors.size() - 1);
    std::uniform_int_distribution<int> offset(-layout.anchor_spread, layout.anchor_spread);
    const Index3& anchor = layout.anchors[which(r)];
    Index3 c{};
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<std::int32_t>(std::clamp<std::int64_t>(
          std::int64_t{anchor[a]} + offset(r), INT32_MIN + 8, INT32_MAX - 8));
    return c;
  });
}

}  // namespace celldda::testing
