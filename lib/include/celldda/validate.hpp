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
  infinite, ///< not NaN, either may be infinite; `span` untouched: a tree traversal, which
            ///< clips the ray to the tree's bounds itself
};

/// Checks a ray against contract section 2 and, with Ends::located, fills `span`. The checks
/// run in a fixed order, so each invalid ray has one reason: non-finite input, zero direction,
/// t0 > t1, then (Ends::located) an end index outside int32.
template <class T>
RayError validate(const Ray<T>& ray, Convention convention, VoxelSpan& span,
                  exact::PathCounts& counts, Ends ends = Ends::located) {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "T is float or double");
  bool finite = ends == Ends::infinite ? !std::isnan(ray.t0) && !std::isnan(ray.t1)
                                       : std::isfinite(ray.t0) && std::isfinite(ray.t1);
  bool moving = false;
  for (int a = 0; a < 3; ++a) {
    finite = finite && std::isfinite(ray.origin[a]) && std::isfinite(ray.direction[a]);
    moving = moving || ray.direction[a] != 0;
  }
  if (!finite) return RayError::non_finite;
  if (!moving) return RayError::zero_direction;
  if (ray.t0 > ray.t1) return RayError::reversed_range;
  const double h = index_offset(convention);
  constexpr std::int64_t lowest = std::numeric_limits<std::int32_t>::min();
  constexpr std::int64_t highest = std::numeric_limits<std::int32_t>::max();
  if (ends != Ends::located) return RayError::none;
  const std::array<double, 3> origin{ray.origin[0], ray.origin[1], ray.origin[2]};
  const std::array<double, 3> direction{ray.direction[0], ray.direction[1], ray.direction[2]};
  if (exact::locate_ends_quickly(origin, direction, ray.t0, ray.t1, h, span.first, span.last)) {
    counts.locations += 6;
    return RayError::none;
  }
  for (int a = 0; a < 3; ++a) {
    const double o = ray.origin[a], d = ray.direction[a];
    const exact::Located first = exact::locate(o, d, ray.t0, h, counts);
    const exact::Located last = ray.t1 == ray.t0 ? first : exact::locate(o, d, ray.t1, h, counts);
    if (!first.in_range || !last.in_range || first.index < lowest || first.index > highest ||
        last.index < lowest || last.index > highest)
      return RayError::index_out_of_range;
    span.first[a] = first.index;
    span.last[a] = last.index;
  }
  return RayError::none;
}

/// floor(v / 2^level) for any int64 v: the block coordinate of voxel v.
constexpr std::int64_t block_of(std::int64_t v, unsigned level) {
  return v >= 0 ? v >> level : -(((-(v + 1)) >> level) + 1);
}

}  // namespace celldda
