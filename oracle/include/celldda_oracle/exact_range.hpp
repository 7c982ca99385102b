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

}  // namespace celldda::oracle
