// Which cells a ray must look into to find every sphere it meets, each cell once, and when no
// cell left can hold a nearer hit (contract section 12).
//
// Setting. Points are bucketed in cells (voxel n spans the world box of index-space
// [n - 1/2, n + 1/2) on each axis through an axis-aligned map of signed scale s_a). A point
// lies in its bucket's box or, when its bucket was computed in rounded arithmetic (OpenVDB's
// PointIndexGrid), at most e cells away from it on each axis (e found exactly at set-up).
// Every radius is at most R.
//
// Claim 1 (reach). If the ray's point x at time t lies in the closed world ball of a point p
// of bucket n, and x lies in the closed box of cell c, then |c_a - n_a| <= k_a with
//     k_a = floor(R / |s_a|) + 1 + e.
// Proof: let n' be p's exact cell, |n'_a - n_a| <= e. In index units along axis a,
// |x_a - p_a| <= R / |s_a|, x_a is within 1/2 of c_a and p_a within 1/2 of n'_a, so
// |c_a - n'_a| <= R / |s_a| + 1, an integer at most floor(R / |s_a|) + 1.
// reach_of takes floor(RN(R / |s_a|)): floor(y) is a double at most y, so RN(y) >= floor(y)
// (rounding is monotone) and the result is never below floor(y); when RN rounds y up to an
// integer the reach is one more than needed, which costs time, not answers.
//
// Claim 2 (each bucket once). Let c_0, c_1, ... be the cells the ray passes, in order (the
// contract's flat list), and N(c) the box of cells within k of c. Each coordinate of c_j is
// monotone in j, so for a fixed cell n the j with n in N(c_j) form one interval.
// A "reach" tree view whose active voxels include every cell within k of a nonempty bucket
// lets the tree walk skip the rest: if a nonempty n lies in N(c_j), c_j is active there. So
// for a nonempty n the interval of j is a run of consecutive cells that the walk reports,
// and looking into N(c) minus N(p) at each reported cell c, p the one reported before it (all
// of N(c) at the first), looks into n exactly once: at the run's first cell. Empty cells may
// be looked into more than once; they hold nothing to test.
//
// Claim 3 (stopping). A hit at time t (the ray's first time in the ball) of a point in bucket n
// puts x(t) in the cell c_m that the flat list holds at t (t_enter(c_m) <= t), and n lies in
// N(c_m) (Claim 1), so c_m is reported and n is looked into at c_m or before. Hence, once every
// reported cell before the cell c entered at t_c has been looked into, every point not yet
// tested has its hit, if any, at a time >= t_c exactly. A hit whose rounded time is below
// RN(t_c) is exactly earlier (rounding is monotone), so it is final: the first hit may stop
// there, and all hits may be reported in order up to it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/ray.hpp"
#include "celldda/world/axis_map.hpp"

namespace celldda::points {

/// The largest reach accepted on an axis: beyond it a step's face holds over 2^26 cells.
inline constexpr std::int64_t max_reach = 1 << 12;

/// Claim 1's k per axis for radii of at most `max_radius` (world units) and buckets at most
/// `displacement` cells from their points' exact cells; false (and `reach` unchanged) when an
/// axis's k would exceed max_reach.
inline bool reach_of(double max_radius, const world::AxisMap& map, std::int64_t displacement,
                     std::array<std::int64_t, 3>& reach) {
  std::array<std::int64_t, 3> k{};
  for (int a = 0; a < 3; ++a) {
    const double quotient = max_radius / std::fabs(map.scale()[a]);
    if (!(quotient < static_cast<double>(max_reach))) return false;
    k[a] = static_cast<std::int64_t>(std::floor(quotient)) + 1 + displacement;
    if (k[a] > max_reach) return false;
  }
  reach = k;
  return true;
}

/// Calls look(cell) for each cell of N(cell) minus N(previous) (all of N(cell) when
/// !has_previous), the boxes of half-widths `reach`: Claim 2's cells for a step. The difference
/// is cut into disjoint slabs, one per axis a on which the boxes differ: the cells beyond
/// N(previous) on axis a and inside it on every axis before a. Cells outside int32 are left
/// out (no bucket lies there). look returns false to stop; returns false when it did.
template <class Look>
bool look_into_new_cells(const Index3& cell, bool has_previous, const Index3& previous,
                         const std::array<std::int64_t, 3>& reach, Look&& look) {
  constexpr std::int64_t lowest = std::numeric_limits<std::int32_t>::min();
  constexpr std::int64_t highest = std::numeric_limits<std::int32_t>::max();
  using Range = std::array<std::int64_t, 2>;  // inclusive
  std::array<Range, 3> box{}, overlap{}, beyond{};
  bool disjoint = !has_previous;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t c = cell[a], p = previous[a];
    box[a] = {c - reach[a], c + reach[a]};
    overlap[a] = {std::max(c, p) - reach[a], std::min(c, p) + reach[a]};
    if (overlap[a][0] > overlap[a][1]) disjoint = true;
    beyond[a] = c > p ? Range{p + reach[a] + 1, box[a][1]} : Range{box[a][0], p - reach[a] - 1};
  }
  const auto look_into = [&](const std::array<Range, 3>& slab) {
    std::array<Range, 3> r = slab;
    for (Range& x : r) x = {std::max(x[0], lowest), std::min(x[1], highest)};
    for (std::int64_t i = r[0][0]; i <= r[0][1]; ++i)
      for (std::int64_t j = r[1][0]; j <= r[1][1]; ++j)
        for (std::int64_t k = r[2][0]; k <= r[2][1]; ++k)
          if (!look(Index3{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
                           static_cast<std::int32_t>(k)}))
            return false;
    return true;
  };
  if (disjoint) return look_into(box);
  for (int a = 0; a < 3; ++a) {
    if (cell[a] == previous[a]) continue;
    std::array<Range, 3> slab = box;
    for (int b = 0; b < a; ++b) slab[b] = overlap[b];
    slab[a] = beyond[a];
    if (!look_into(slab)) return false;
  }
  return true;
}

}  // namespace celldda::points
