// A ray's eight numbers as exact rationals. Internal to the oracle.
#pragma once

#include <array>

#include <gmpxx.h>

namespace celldda::oracle {

/// The ray of contract section 2 with every component exact: mpq_class(double) is exact.
struct ExactRay {
  std::array<mpq_class, 3> origin;
  std::array<mpq_class, 3> direction;
  mpq_class t0;
  mpq_class t1;
};

/// `ox oy oz dx dy dz t0 t1`, all finite, as exact rationals.
inline ExactRay to_exact(const std::array<double, 8>& ray) {
  ExactRay exact;
  for (int a = 0; a < 3; ++a) {
    exact.origin[a] = ray[a];
    exact.direction[a] = ray[3 + a];
  }
  exact.t0 = ray[6];
  exact.t1 = ray[7];
  return exact;
}

/// The world ray through x = T + s u as the exact index-space ray u(t) = (o - T) / s + t d / s:
/// the same t, so the same times.
inline ExactRay to_index_space(ExactRay world, const std::array<double, 3>& translation,
                               const std::array<double, 3>& scale) {
  for (int a = 0; a < 3; ++a) {
    world.origin[a] = (world.origin[a] - mpq_class(translation[a])) / mpq_class(scale[a]);
    world.direction[a] /= mpq_class(scale[a]);
  }
  return world;
}

}  // namespace celldda::oracle
