// The point queries (celldda/points/point_hits.hpp) equal the brute force
// (tests/support/point_hits_check.hpp: every ball by oracle/points's CORE reference) on small
// sets of balls centred on, beside or between cell boundaries with radii up to six voxels
// (sphere_generators.hpp), in the cells of a uniform or translated map, bucketed exactly
// (tests/support/set_point_scene.hpp), for rays built about one of the balls.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <vector>

#include "celldda/points/sphere_hit.hpp"
#include "sphere_generators.hpp"
#include "support/point_hits_check.hpp"
#include "support/set_point_scene.hpp"

namespace celldda::props {
namespace {

RC_GTEST_PROP(PointHitsVsBruteForce, EveryQuery, ()) {
  const double scale = *rc::gen::element(1.0, 0.5, 0.25, 0.1, 3.0);
  const double translation = *rc::gen::element(0.0, 0.5, -1.25);
  world::AxisMap map;
  RC_ASSERT(world::AxisMap::make({translation, translation, translation}, {scale, scale, scale}, map) ==
            world::MapError::none);
  // Balls in index units, taken to world coordinates (each coordinate rounded once).
  const std::vector<points::Sphere> index_balls =
      *rc::gen::resize(12, rc::gen::nonEmpty(rc::gen::container<std::vector<points::Sphere>>(boundary_sphere())));
  std::vector<points::Sphere> balls;
  for (const points::Sphere& b : index_balls) {
    points::Sphere w;
    for (int a = 0; a < 3; ++a) w.center[a] = std::fma(scale, b.center[a], translation);
    w.radius = scale * b.radius;
    balls.push_back(w);
  }
  const std::size_t aimed = *rc::gen::inRange<std::size_t>(0, balls.size());
  const Ray<double> index_ray = *ray_for_sphere(index_balls[aimed]);
  Ray<double> ray = index_ray;
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = std::fma(scale, index_ray.origin[a], translation);
    ray.direction[a] = scale * index_ray.direction[a];
  }
  for (const points::Sphere& b : balls) RC_PRE(points::check_sphere_query(ray, b) == points::SphereError::none);
  testing::SetPointScene set;
  RC_PRE(set.build(balls, map));
  const testing::PointHitsCheck check = testing::check_point_hits(set.scene(), balls, ray);
  if (!check.difference.empty()) RC_FAIL(check.difference);
  RC_CLASSIFY(check.expected.empty(), "no hit");
  RC_CLASSIFY(check.expected.size() >= 2, "several hits");
}

}  // namespace
}  // namespace celldda::props
