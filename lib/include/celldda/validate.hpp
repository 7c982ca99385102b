// Ray validation (contract section 2) and the exact set-up every mode shares: the voxel that
// holds the ray's exact point at t0 and at t1 on each axis.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/exact/location.hpp"
#include "celldda/exact/path_counts.hpp"
#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"

namespace celldda {

/// The exact voxel (level 0) indices at both ends of a valid ray, per axis. Along a ray each
/// index is monotone, so these bound every index the traversal visits.
struct VoxelSpan {
  std::array<std::int64_t, 3> first{};  ///< at t0
  std::array<std::int64_t, 3> last{};   ///< at t1
};

/// The offset h with index = floor(x + h): 1/2 for cells, 0 for nodes.
constexpr double index_offset(Convention convention) {
  return convention == Convention::cell ? 0.5 : 0.0;
}

/// What validate() asks of a ray's ends t0 and t1.
enum class Ends : std::uint8_t {
  located,  ///< finite, their voxels inside int32, and `span` filled: the flat traversal
  finite,   ///< finite; `span` untouched: a caller that locates the ends on its own lattice
  infinite, ///< t0 below +inf and t1 above -inf (so neither NaN, and t0 may be -inf and t1
            ///< +inf); `span` untouched: a tree traversal, which clips the ray to the tree's
            ///< bounds itself
};

namespace detail {

// The end voxels one axis and one end at a time, with locate()'s exact fallback: what
// validate() does when locate_ends_quickly() declines. Out of line, so that the common path
// keeps its registers.
CELLDDA_COLD inline RayError locate_ends_one_by_one(const std::array<double, 3>& origin,
                                                   const std::array<double, 3>& direction,
                                                   double t0, double t1, double h, VoxelSpan& span,
                                                   exact::PathCounts& counts) {
  constexpr std::int64_t lowest = std::numeric_limits<std::int32_t>::min();
  constexpr std::int64_t highest = std::numeric_limits<std::int32_t>::max();
  for (int a = 0; a < 3; ++a) {
    const double o = origin[a], d = direction[a];
    const exact::Located first = exact::locate(o, d, t0, h, counts);
    const exact::Located last = t1 == t0 ? first : exact::locate(o, d, t1, h, counts);
    if (!first.in_range || !last.in_range || first.index < lowest || first.index > highest ||
        last.index < lowest || last.index > highest)
      return RayError::index_out_of_range;
    span.first[a] = first.index;
    span.last[a] = last.index;
  }
  return RayError::none;
}

}  // namespace detail

/// Checks a ray against contract section 2 and, with Ends::located, fills `span`. The checks
/// run in a fixed order, so each invalid ray has one reason: non-finite input, zero direction,
/// t0 > t1, then (Ends::located) an end index outside int32.
template <class T>
RayError validate(const Ray<T>& ray, Convention convention, VoxelSpan& span,
                  exact::PathCounts& counts, Ends ends = Ends::located) {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "T is float or double");
  constexpr T inf = std::numeric_limits<T>::infinity();
  bool finite = ends == Ends::infinite ? inf > ray.t0 && ray.t1 > -inf
                                       : std::isfinite(ray.t0) && std::isfinite(ray.t1);
  bool moving = false;
  for (int a = 0; a < 3; ++a) {
    finite = finite && std::isfinite(ray.origin[a]) && std::isfinite(ray.direction[a]);
    moving = moving || ray.direction[a] != 0;
  }
  if (!finite) return RayError::non_finite;
  if (!moving) return RayError::zero_direction;
  if (ray.t0 > ray.t1) return RayError::reversed_range;
  if (ends != Ends::located) return RayError::none;
  const double h = index_offset(convention);
  const std::array<double, 3> origin{ray.origin[0], ray.origin[1], ray.origin[2]};
  const std::array<double, 3> direction{ray.direction[0], ray.direction[1], ray.direction[2]};
  if (exact::locate_ends_quickly(origin, direction, ray.t0, ray.t1, h, span.first, span.last)) {
    counts.locations += 6;
    return RayError::none;
  }
  return detail::locate_ends_one_by_one(origin, direction, ray.t0, ray.t1, h, span, counts);
}

// >> of a negative value is implementation-defined before C++20, which makes it arithmetic (a
// floor); every compiler celldda builds with already shifts so.
static_assert((std::int64_t{-5} >> 1) == -3, "an arithmetic right shift of signed integers");

/// floor(v / 2^level) for any int64 v and level below 64: the block coordinate of voxel v.
/// Branch-free: voxels on both sides of 0 are common, and a branch on the sign mispredicts.
constexpr std::int64_t block_of(std::int64_t v, unsigned level) { return v >> level; }

}  // namespace celldda
