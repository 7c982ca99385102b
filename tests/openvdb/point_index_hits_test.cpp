// Ray hits on a PointIndexGrid's points (celldda_openvdb/point_index_hits.hpp) against the
// brute force of tests/support/point_hits_check.hpp: every point of the set tested by the CORE
// reference of oracle/points (hit or not, and the exact order of entry times), never by the
// library's walk. Point sets are
// concentrated on cell boundaries, half-integers and leaf boundaries; radii from 0 to several
// voxels, uniform and per point; maps uniform, anisotropic and translated; each set through both
// lookups, the grid's buckets and the ball lists, each through both walks, tree and flat.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/points/point_hits.hpp"
#include "celldda_openvdb/point_index_hits.hpp"
#include "support/point_list.hpp"
#include "support/boundary_coordinates.hpp"
#include "support/boundary_rays.hpp"
#include "support/point_hits_check.hpp"

namespace celldda::vdb {
namespace {

using testing::PointList;

using Spheres = PointIndexSpheres<PointList>;

struct MapCase {
  std::string name;
  ::openvdb::math::Transform::Ptr transform;
};

std::vector<MapCase> transforms() {
  namespace math = ::openvdb::math;
  std::vector<MapCase> setups;
  setups.push_back({"voxel 1", math::Transform::createLinearTransform(1.0)});
  setups.push_back({"voxel 0.5", math::Transform::createLinearTransform(0.5)});
  setups.push_back({"voxel 0.1", math::Transform::createLinearTransform(0.1)});
  setups.push_back({"scale (0.3, 0.25, 0.7) translate (1.5, -2, 0.125)",
                    math::Transform::Ptr(new math::Transform(math::MapBase::Ptr(
                        new math::ScaleTranslateMap(math::Vec3d(0.3, 0.25, 0.7),
                                                    math::Vec3d(1.5, -2, 0.125)))))});
  return setups;
}

using testing::boundary_index_coordinate;

double world_of_index(const ::openvdb::math::Transform& transform, int axis, double u) {
  return transform.indexToWorld(::openvdb::Vec3d(u, u, u))[axis];
}

struct Scene {
  PointList points;
  std::vector<double> radii;  // empty: uniform
  double uniform_radius = 0;
};

Scene random_scene(std::mt19937_64& random, const ::openvdb::math::Transform& transform,
                   double voxel) {
  Scene scene;
  const int count = 20 + static_cast<int>(random() % 200);
  for (int n = 0; n < count; ++n) {
    ::openvdb::Vec3R p;
    for (int a = 0; a < 3; ++a) p[a] = world_of_index(transform, a, boundary_index_coordinate(random));
    scene.points.positions.push_back(p);
  }
  const double radii[] = {0, 0x1p-30, 0.1, 0.5, 1, 2.5};  // in voxels
  if (random() % 2) {
    scene.uniform_radius = radii[random() % 6] * voxel;
  } else {
    for (int n = 0; n < count; ++n) scene.radii.push_back(radii[random() % 6] * voxel);
  }
  return scene;
}

Ray<double> random_ray(std::mt19937_64& random, const Scene& scene,
                       const ::openvdb::math::Transform& transform) {
  std::array<double, 3> origin{};
  for (int a = 0; a < 3; ++a) origin[a] = world_of_index(transform, a, boundary_index_coordinate(random));
  return testing::boundary_ray(random, origin, scene.points.positions);
}

TEST(PointIndexHits, EveryQueryMatchesTheBruteForce) {
  const std::uint64_t seed = 20261217;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  ::openvdb::initialize();
  std::uint64_t tested_first = 0, tested_all = 0, hits_seen = 0, rays_hit = 0, rays = 0,
                rays_hit_twice = 0, displaced_sets = 0;
  for (const MapCase& setup : transforms()) {
    const double voxel = setup.transform->voxelSize()[0];
    for (int trial = 0; trial < 20; ++trial) {
      const Scene scene = random_scene(random, *setup.transform, voxel);
      const auto grid = ::openvdb::tools::createPointIndexGrid<::openvdb::tools::PointIndexGrid>(
          scene.points, *setup.transform);
      const PointRadii radii{scene.uniform_radius, scene.radii.empty() ? nullptr : &scene.radii};
      const Spheres buckets(*grid, scene.points, radii, PointLookup::grid_buckets);
      const Spheres lists(*grid, scene.points, radii, PointLookup::ball_lists);
      ASSERT_EQ(buckets.error(), PointSetError::none) << setup.name;
      ASSERT_EQ(lists.error(), PointSetError::none) << setup.name;
      ASSERT_EQ(lists.lookup(), PointLookup::ball_lists);
      displaced_sets += buckets.displacement() > 0;
      std::vector<points::Sphere> balls;
      for (std::uint64_t n = 0; n < scene.points.size(); ++n) balls.push_back(buckets.ball(n));
      for (int r = 0; r < 30; ++r) {
        const Ray<double> ray = random_ray(random, scene, *setup.transform);
        SCOPED_TRACE(setup.name + " trial " + std::to_string(trial) + " ray " + testing::hex_ray(ray));
        for (const Spheres* spheres : {&buckets, &lists}) {
          const char* lookup = spheres == &lists ? "ball lists" : "grid buckets";
          EXPECT_EQ(testing::check_point_hits(spheres->scene(PointWalk::flat), balls, ray).difference, "")
              << lookup << ", flat walk";
          const testing::PointHitsCheck check = testing::check_point_hits(spheres->scene(PointWalk::tree), balls, ray);
          EXPECT_EQ(check.difference, "") << lookup << ", tree walk";
          tested_all += check.tested_for_all;
          tested_first += check.tested_for_first;
          if (spheres == &lists) continue;
          ++rays;
          rays_hit += !check.expected.empty();
          rays_hit_twice += check.expected.size() >= 2;
          hits_seen += check.expected.size();
        }
      }
    }
  }
  std::printf("%llu rays, %llu with hits, %llu with two or more, %llu hits; points tested: %llu "
              "for all hits, %llu for the first\n",
              static_cast<unsigned long long>(rays), static_cast<unsigned long long>(rays_hit),
              static_cast<unsigned long long>(rays_hit_twice),
              static_cast<unsigned long long>(hits_seen), static_cast<unsigned long long>(tested_all),
              static_cast<unsigned long long>(tested_first));
  std::printf("%llu point sets where OpenVDB buckets a point outside its exact cell\n",
              static_cast<unsigned long long>(displaced_sets));
  // The sets must exercise what is compared, and the first hit must stop early.
  EXPECT_GT(rays_hit, rays / 4);
  EXPECT_GT(rays_hit_twice, rays / 10);  // the order of several hits is compared
  EXPECT_LT(tested_first, tested_all);
  EXPECT_GT(displaced_sets, 0u);  // the displacement of Claim 1 is needed and exercised
}

}  // namespace
}  // namespace celldda::vdb
