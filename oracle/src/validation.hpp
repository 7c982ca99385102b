// The rejection rules of contract section 2, in the order every implementation checks them.
// Internal to the oracle.
#pragma once

#include <array>

#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "exact_ray.hpp"

namespace celldda::oracle {

/// The first reason the ray `ox oy oz dx dy dz t0 t1` cannot be traced in `convention`, or
/// RayError::none: non_finite, zero_direction, reversed_range, then index_out_of_range when
/// the voxel index (level 0) at t0 or t1 leaves int32 on some axis. The index moves
/// monotonically along a ray, so the two ends bound it over all of [t0, t1], at every level.
RayError validate(const std::array<double, 8>& ray, Convention convention);

/// The same for a world ray whose exact index-space ray is `index_ray` (exact_ray.hpp's
/// to_index_space): the index check is made on that ray.
RayError validate(const std::array<double, 8>& ray, const ExactRay& index_ray,
                  Convention convention);

}  // namespace celldda::oracle
