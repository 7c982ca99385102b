// The oracle over an exact sub-range of a ray: the run-length list of c(t) for t in
// [t_low, t_high], both exact rationals (a clip to a box ends at crossing instants, which are
// no doubles), and c at one exact instant. What a brute-force reference for sparse trees needs
// to look at the parts of a long ray near a tree's nodes only.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <CGAL/Exact_rational.h>

#include "celldda/ray.hpp"
#include "celldda_oracle/oracle.hpp"

namespace celldda::oracle {

/// A ray's line `ox oy oz dx dy dz`, each number at its exact value, with a nonzero direction.
using Line = std::array<double, 6>;

/// The run-length list of c(t) (contract section 3) over [t_low, t_high], t_low <= t_high, at
/// most max_entries entries (`truncated` says when cut). The voxel indices over that range
/// must fit int32.
std::vector<ExactEntry> trace_exact_range(const Line& line, Grid grid,
                                          const CGAL::Exact_rational& t_low,
                                          const CGAL::Exact_rational& t_high,
                                          std::size_t max_entries, bool& truncated);

/// c(t): the cell, node or block (as its origin) that holds the exact point at t; its indices
/// must fit int32.
Index3 cell_at(const Line& line, Grid grid, const CGAL::Exact_rational& t);

/// An axis-aligned map in the oracle's own terms (contract section 10): the world coordinate
/// x_a = translation[a] + scale[a] * u_a of the index-space coordinate u_a, in exact rationals.
/// A world line is traced as the exact rational index-space line u(t) = (o - T) / s + t d / s,
/// so cell i's world box along axis a is bounded by T + s (i - h) and T + s (i + 1 - h)
/// exactly; no scale may be zero.
struct WorldMap {
  std::array<double, 3> translation{0, 0, 0};
  std::array<double, 3> scale{1, 1, 1};
};

/// trace() for a ray in world coordinates through `map`: the same rejections, in the same
/// order, with the end voxels located in world space exactly.
Answer trace_world(const std::array<double, 8>& ray, const WorldMap& map, Grid grid,
                   std::size_t max_entries);

/// trace_exact_range() for a world line through `map`.
std::vector<ExactEntry> trace_exact_range(const Line& line, const WorldMap& map, Grid grid,
                                          const CGAL::Exact_rational& t_low,
                                          const CGAL::Exact_rational& t_high,
                                          std::size_t max_entries, bool& truncated);

/// cell_at() for a world line through `map`.
Index3 cell_at(const Line& line, const WorldMap& map, Grid grid, const CGAL::Exact_rational& t);

}  // namespace celldda::oracle
