// The exact reference traversal of contract section 3, computed in rational arithmetic
// straight from the membership function c(t). It shares no stepping code with the library:
// its answers are what the library's exact mode is checked against.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <CGAL/Exact_rational.h>

#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda_oracle/rounding.hpp"

namespace celldda::oracle {

/// One run of c(t): the cell, node or block `ijk` (at level L > 0, the block's origin, a
/// multiple of 2^L) holds the exact point for t from t_enter to t_exit, both exact.
struct ExactEntry {
  Index3 ijk{};
  CGAL::Exact_rational t_enter;
  CGAL::Exact_rational t_exit;
};

/// The oracle's answer for one ray: a rejection reason, or the run-length list of c(t).
struct Answer {
  RayError error = RayError::none;  ///< none when the ray was traced
  std::vector<ExactEntry> entries;  ///< empty when rejected
  bool truncated = false;           ///< the list holds only the first max_entries entries
};

/// Traces the ray `ox oy oz dx dy dz t0 t1`, each number taken at its exact value (a float
/// ray is passed widened to double, which is exact). Rejections are checked in order:
/// non_finite, zero_direction, reversed_range, then index_out_of_range when the voxel index
/// (level 0, same convention) at t0 or t1 leaves int32 on some axis. The work is
/// O(min(length, max_entries)), never proportional to a cut-off remainder.
/// Throws std::invalid_argument when grid.level > celldda::max_level.
Answer trace(const std::array<double, 8>& ray, Grid grid, std::size_t max_entries);

/// The same for a celldda::Ray of float or double.
template <class T>
Answer trace(const Ray<T>& ray, Grid grid, std::size_t max_entries) {
  return trace({static_cast<double>(ray.origin[0]), static_cast<double>(ray.origin[1]),
                static_cast<double>(ray.origin[2]), static_cast<double>(ray.direction[0]),
                static_cast<double>(ray.direction[1]), static_cast<double>(ray.direction[2]),
                static_cast<double>(ray.t0), static_cast<double>(ray.t1)},
               grid, max_entries);
}

}  // namespace celldda::oracle
