// The oracle over the part of a ray inside one box of voxels: the times the exact segment is
// in the box, clipped in exact rationals, and the oracle's own list over them. What a
// brute-force reference for a sparse tree traces near each leaf, tile or node, so that a tree
// spread over int32 costs the size of its nodes, not the space between them. No tree library
// and none of celldda's stepping: only trace_exact_range (exact_range.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include <CGAL/Exact_rational.h>

#include "celldda/ray.hpp"
#include "celldda_oracle/exact_range.hpp"
#include "celldda_oracle/oracle.hpp"

namespace celldda::oracle {

/// An inclusive box of voxel indices (level 0), lo <= hi on every axis.
struct VoxelBox {
  Index3 lo{};
  Index3 hi{};
};

/// The oracle's list at block level `level` in `convention` over the exact times t in
/// [t_low, t_high] at which the ray's point lies in `box` (voxel i's cell on an axis is
/// [i - h, i + 1 - h) with h = 1/2 for cells, 0 for nodes): their closed hull [low, high],
/// less an end entry whose point lies outside the box (where the ray enters or leaves through
/// a face that belongs to the neighbour; its index may even be beyond int32). Strictly between
/// low and high the point is inside the box on every axis. Empty when the ray misses the box;
/// at most `cap` entries, `*truncated` (when given) saying whether the list was cut. Given a
/// WorldMap, `line` is in world coordinates and the box in index space: the exact index-space
/// line (o - T) / s + t d / s is clipped (contract section 10).
inline std::vector<ExactEntry> trace_in_box(const Line& line, Convention convention,
                                            unsigned level, const CGAL::Exact_rational& t_low,
                                            const CGAL::Exact_rational& t_high,
                                            const VoxelBox& box, std::size_t cap,
                                            bool* truncated = nullptr,
                                            const WorldMap& map = WorldMap{}) {
  using Rational = CGAL::Exact_rational;
  if (truncated != nullptr) *truncated = false;
  const Rational h = convention == Convention::cell ? Rational(1, 2) : Rational(0);
  Rational low = t_low, high = t_high;
  std::array<Rational, 3> origin, direction, lower, upper;
  for (int a = 0; a < 3; ++a) {
    origin[a] = (Rational(line[a]) - Rational(map.translation[a])) / Rational(map.scale[a]);
    direction[a] = Rational(line[3 + a]) / Rational(map.scale[a]);
    const Rational& o = origin[a];
    const Rational& d = direction[a];
    lower[a] = Rational(box.lo[a]) - h;
    upper[a] = Rational(box.hi[a]) + 1 - h;
    if (d == 0) {
      if (!(lower[a] <= o && o < upper[a])) return {};
      continue;
    }
    Rational enter = (lower[a] - o) / d, leave = (upper[a] - o) / d;
    if (d < 0) std::swap(enter, leave);
    low = std::max(low, enter);
    high = std::min(high, leave);
  }
  if (low > high) return {};
  const auto inside_at = [&](const Rational& t) {
    for (int a = 0; a < 3; ++a) {
      const Rational x = origin[a] + t * direction[a];
      if (!(lower[a] <= x && x < upper[a])) return false;
    }
    return true;
  };
  bool cut = false;
  std::vector<ExactEntry> traced =
      trace_exact_range(line, map, {convention, level}, low, high, cap, cut);
  if (truncated != nullptr) *truncated = cut;
  if (!traced.empty() && !cut && !inside_at(high)) traced.pop_back();
  if (!traced.empty() && !inside_at(low)) traced.erase(traced.begin());
  return traced;
}

}  // namespace celldda::oracle
