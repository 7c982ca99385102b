#include "validation.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <gmpxx.h>

#include "axis_lattice.hpp"
#include "exact_ray.hpp"

namespace celldda::oracle {
namespace {

bool voxel_indices_fit_int32(const ExactRay& ray, Convention convention) {
  const mpz_class lowest(static_cast<long>(std::numeric_limits<std::int32_t>::min()));
  const mpz_class highest(static_cast<long>(std::numeric_limits<std::int32_t>::max()));
  mpz_class index;
  for (int a = 0; a < 3; ++a) {
    const AxisLattice voxels(ray.origin[a], ray.direction[a], convention, 0);
    for (const mpq_class* t : {&ray.t0, &ray.t1}) {
      voxels.index_at(*t, index);
      if (index < lowest || index > highest) return false;
    }
  }
  return true;
}

}  // namespace

RayError validate(const std::array<double, 8>& ray, const ExactRay& index_ray,
                  Convention convention) {
  for (double value : ray) {
    if (!std::isfinite(value)) return RayError::non_finite;
  }
  if (ray[3] == 0 && ray[4] == 0 && ray[5] == 0) return RayError::zero_direction;
  if (ray[6] > ray[7]) return RayError::reversed_range;
  if (!voxel_indices_fit_int32(index_ray, convention)) return RayError::index_out_of_range;
  return RayError::none;
}

RayError validate(const std::array<double, 8>& ray, Convention convention) {
  // to_exact() needs finite numbers: the checks before the index check come first.
  for (double value : ray) {
    if (!std::isfinite(value)) return RayError::non_finite;
  }
  return validate(ray, to_exact(ray), convention);
}

}  // namespace celldda::oracle
