// Test support: the rays the point adapters' tests trace, from an origin near the boundaries
// (drawn by the caller, tests/support/boundary_coordinates.hpp): along an axis, at one of the
// points, or in any direction; and a ray in hex floats for a failure's message.
#pragma once

#include <array>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "celldda/ray.hpp"

namespace celldda::testing {

/// A ray from `origin`: one in four along an axis, one in four at a random one of `points`
/// (anything indexable as p[0], p[1], p[2]), else any direction; t0 0 (or, one in three,
/// 0.25), t1 64.
template <class Point>
Ray<double> boundary_ray(std::mt19937_64& random, const std::array<double, 3>& origin,
                         const std::vector<Point>& points) {
  Ray<double> ray;
  ray.origin = origin;
  std::uniform_real_distribution<double> unit(-1, 1);
  const int kind = static_cast<int>(random() % 4);
  if (kind == 0) {  // along an axis
    ray.direction[random() % 3] = random() % 2 ? 1 : -1;
  } else if (kind == 1) {  // at a point
    const Point& c = points[random() % points.size()];
    for (int a = 0; a < 3; ++a) ray.direction[a] = c[a] - ray.origin[a];
    if (ray.direction == std::array<double, 3>{0, 0, 0}) ray.direction[0] = 1;
  } else {
    for (double& d : ray.direction) d = unit(random);
  }
  ray.t0 = random() % 3 ? 0 : 0.25;
  ray.t1 = 64;
  return ray;
}

/// The ray in %a, for messages.
inline std::string hex_ray(const Ray<double>& ray) {
  char text[256];
  std::snprintf(text, sizeof text, "o (%a %a %a) d (%a %a %a) t [%a %a]", ray.origin[0], ray.origin[1],
                ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2], ray.t0, ray.t1);
  return text;
}

}  // namespace celldda::testing
