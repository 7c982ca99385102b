// Test support: level-set spheres made with OpenVDB's tools::createLevelSetSphere, seeded rays
// at them in index space (from outside, from inside, grazing), the sphere's exact signed
// distance in index space, and the error bound a refined hit is checked against. OpenVDB's
// headers: include only from tests that use OpenVDB.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include "celldda/ray.hpp"

namespace celldda::testing {

/// createLevelSetSphere's arguments: world radius and centre, voxel size, half-width (voxels).
struct SphereSpec {
  float radius;
  std::array<float, 3> centre;
  float voxel_size;
  float half_width;
};

/// A level-set sphere and its index-space geometry as createLevelSetSphere computes it: centre
/// c = float(C / s) per axis and radius r0 = float(R / s), in voxels; a voxel (i, j, k) holds
/// s * float(|(i, j, k) - c| - r0) inside the narrow band |.| < half_width.
struct Sphere {
  openvdb::FloatGrid::Ptr grid;
  std::array<double, 3> centre{};
  double radius = 0;
  double half_width = 0;
  double voxel_size = 0;

  explicit Sphere(const SphereSpec& spec)
      : grid(openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
            spec.radius, openvdb::Vec3f(spec.centre[0], spec.centre[1], spec.centre[2]),
            spec.voxel_size, spec.half_width)),
        radius(spec.radius / spec.voxel_size), half_width(spec.half_width), voxel_size(spec.voxel_size) {
    for (int a = 0; a < 3; ++a) centre[a] = static_cast<float>(spec.centre[a] / spec.voxel_size);
  }

  /// The exact sphere's signed distance at p (index space, voxels), computed in double.
  double distance(const std::array<double, 3>& p) const {
    return std::sqrt((p[0] - centre[0]) * (p[0] - centre[0]) + (p[1] - centre[1]) * (p[1] - centre[1]) +
                     (p[2] - centre[2]) * (p[2] - centre[2])) - radius;
  }

  /// How far a stored value / s may be from the distance at its voxel: createLevelSetSphere's
  /// float arithmetic (i - c, three squares, two sums, a sqrt, - r0, then * s; each rounding at
  /// most 2^-24 of a quantity whose square root or value is at most r0 + w) gives at most about
  /// 6 * 2^-24 (r0 + w); 8 covers the second-order terms.
  double value_error() const { return 8 * 0x1p-24 * (radius + half_width); }

  /// How far `distance` of the double point o + t d may be from the exact one: a dozen double
  /// roundings, each at most 2^-53 of a magnitude below the sum bounded here.
  double distance_rounding(const std::array<double, 3>& o, const std::array<double, 3>& d, double t) const {
    double scale = radius;
    for (int a = 0; a < 3; ++a) scale += std::fabs(o[a]) + std::fabs(t * d[a]) + std::fabs(centre[a]);
    return 16 * 0x1p-53 * scale;
  }
};

/// The three kinds of rays a level-set test needs.
enum class RayKind { outside, inside, grazing };

/// A seeded index-space ray at the sphere: from outside the band aimed inside the sphere, from
/// deep inside in a random direction, or from outside aimed at a point near the surface's
/// silhouette (the ray meets the band tangentially, within about a voxel of the surface).
template <class T>
Ray<T> sphere_ray(std::mt19937_64& random, const Sphere& sphere, RayKind kind) {
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> unit(0, 1);
  const auto direction = [&] {
    std::array<double, 3> n{normal(random), normal(random), normal(random)};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& x : n) x /= length;
    return n;
  };
  const double r = sphere.radius;
  const std::array<double, 3> n = direction();
  std::array<double, 3> from{}, to{};
  const double far = r + sphere.half_width + 4 + 4 * unit(random);
  if (kind == RayKind::inside) {
    const double depth = 0.8 * r * unit(random);
    const std::array<double, 3> m = direction();
    for (int a = 0; a < 3; ++a) {
      from[a] = sphere.centre[a] + depth * n[a];
      to[a] = from[a] + m[a];
    }
  } else {
    // A unit vector across n, for the grazing ray's offset from the centre.
    std::array<double, 3> m = direction();
    const double along = m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
    double length = 0;
    for (int a = 0; a < 3; ++a) length += (m[a] - along * n[a]) * (m[a] - along * n[a]);
    length = std::sqrt(length);
    const double offset = kind == RayKind::grazing ? r + 2 * unit(random) - 1 : r * 0.9 * unit(random);
    for (int a = 0; a < 3; ++a) {
      to[a] = sphere.centre[a] + offset * (m[a] - along * n[a]) / length;
      // Grazing: parallel to n, so the line passes the centre at distance `offset` exactly.
      from[a] = kind == RayKind::grazing ? to[a] + far * n[a] : sphere.centre[a] + far * n[a];
    }
  }
  Ray<T> ray;
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = static_cast<T>(from[a]);
    ray.direction[a] = static_cast<T>(to[a] - from[a]);
  }
  // Far enough to leave the sphere's band on the other side (|d| >= about 1 voxel a unit t).
  ray.t0 = 0;
  ray.t1 = unit(random) < 0.25 ? std::numeric_limits<T>::infinity() : static_cast<T>(4 * far);
  return ray;
}

}  // namespace celldda::testing
