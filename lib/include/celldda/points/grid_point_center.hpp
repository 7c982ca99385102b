// The exact ball of a point that a grid stores as a voxel and an offset (an OpenVDB
// PointDataGrid: the voxel's integer coordinate v and the position attribute's decoded
// voxel-space offset w, a float), through an axis-aligned map: per axis
//     c_a = T_a + s_a (v_a + w_a)   in real arithmetic (contract section 13),
// the arithmetic that places the voxels' boxes (contract section 11). No double need hold c_a,
// so the centre comes as sphere_hit.hpp's `center` and tail: the nonoverlapping expansion of
// T_a + s_a v_a + s_a w_a, its largest component in `center`, the others in the tail.
//
// Exactness: s_a v_a and s_a w_a are two_product pairs, exact because each product's lowest bit
// is at least 2^-452 2^-149 (AxisMap keeps 2^-400 <= |s_a| <= 2^400, so s_a is a multiple of
// 2^-452; v_a is an integer, w_a a float) and none overflows (|v_a| <= 2^31, |w_a| < 2^128).
// Grow-Expansion (exact/expansion.hpp) adds the five parts exactly into at most five
// nonoverlapping components, so the tail's four places suffice, and a nonoverlapping tail
// component is below the next one's lowest bit, at most 2^-52 times it. Whether the centre
// lies in sphere_hit.hpp's domain (its bits no finer than 2^-112) is check_sphere_query's
// question; an adapter asks it once per point at set-up.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/expansion.hpp"
#include "celldda/exact/index_search.hpp"
#include "celldda/points/ball_lists.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/world/axis_map.hpp"

namespace celldda::points {

/// The ball of radius `radius` about T + s (voxel + offset), exactly, per axis.
inline Sphere grid_point_ball(const world::AxisMap& map, const std::array<std::int32_t, 3>& voxel,
                              const std::array<float, 3>& offset, double radius) {
  static_assert(center_tail_size + 1 >= 5, "the tail holds every component but the largest");
  Sphere ball;
  ball.radius = radius;
  for (int a = 0; a < 3; ++a) {
    const double s = map.scale()[a];
    const exact::TwoTerm sv = exact::two_product(s, static_cast<double>(voxel[a]));
    const exact::TwoTerm sw = exact::two_product(s, static_cast<double>(offset[a]));
    std::array<double, 5> parts{};  // increasing magnitude
    std::size_t size = 0;
    for (double x : {map.translation()[a], sv.hi, sv.lo, sw.hi, sw.lo})
      size = exact::grow_expansion(parts.data(), size, x);
    if (size == 0) continue;  // the centre is 0 on this axis
    ball.center[a] = parts[size - 1];
    for (std::size_t i = 0; i + 1 < size; ++i) ball.center_tail[a][i] = parts[size - 2 - i];
  }
  return ball;
}

/// The cell box (ball_lists.hpp) of the ball of radius `radius` about T + s (voxel + offset),
/// exactly, clamped to int32. In index space u = (x - T) / s the ball spans
/// [v + w - r / |s|, v + w + r / |s|] on each axis, whichever the sign of s, and cells are
/// half-open in u, so each end's cell is the largest k with k - 1/2 <= v + w + sigma r / |s|
/// (sigma = -1, 1), that is with
///     sigma r + w |s| + (v + 1/2 - k) |s| >= 0.
/// v + 1/2 - k is a double (|v - k| <= 2^33), the two products are exact two_product pairs
/// (as in grid_point_ball: AxisMap's range), and Grow-Expansion adds the five doubles exactly,
/// so the sign is its largest component's. The predicate holds up to the answer and not after
/// it; a rounded guess starts the search. An end beyond int32 clamps to int32's end (no cell
/// lies beyond).
inline CellBox grid_point_cell_box(const world::AxisMap& map, const std::array<std::int32_t, 3>& voxel,
                                   const std::array<float, 3>& offset, double radius) {
  constexpr std::int64_t lowest = std::numeric_limits<std::int32_t>::min();
  constexpr std::int64_t highest = std::numeric_limits<std::int32_t>::max();
  CellBox box;
  for (int a = 0; a < 3; ++a) {
    const double scale = std::fabs(map.scale()[a]);
    const double v = voxel[a], w = offset[a];
    const exact::TwoTerm sw = exact::two_product(w, scale);
    for (const double sigma : {-1.0, 1.0}) {
      const auto holds = [&](std::int64_t k) {
        const exact::TwoTerm sk = exact::two_product(v + 0.5 - static_cast<double>(k), scale);
        std::array<double, 5> parts{};
        std::size_t size = 0;
        for (double x : {sigma * radius, sw.hi, sw.lo, sk.hi, sk.lo}) size = exact::grow_expansion(parts.data(), size, x);
        return size == 0 || parts[size - 1] > 0;
      };
      std::int64_t end = highest;
      if (!holds(lowest))
        end = lowest;
      else if (!holds(highest + 1))
        end = exact::largest_holding(lowest, highest + 1, exact::index_guess(v + w + sigma * radius / scale, 0.5), holds);
      (sigma < 0 ? box.lo : box.hi)[a] = static_cast<std::int32_t>(end);
    }
  }
  return box;
}

/// floor(w + 1/2) exactly: how many cells from its voxel the point at offset w lies (cell v
/// spans [v - 1/2, v + 1/2) in index space). floor(RN(w + 1/2)) is it for every float w: the
/// sum rounds only when |w| < 2^-29, and then stays in (0, 1).
inline double cell_shift_of(float w) { return std::floor(static_cast<double>(w) + 0.5); }

}  // namespace celldda::points
