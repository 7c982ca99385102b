// OpenVDB's own TestLevelSetRayIntersector (tests and testMissedIntersections), reproduced:
// openvdb/openvdb/unittest/TestLevelSetRayIntersector.cc at AcademySoftwareFoundation/openvdb
// commit 568538e9ecee4aa4da1735c2cbd7ad27bea1c2d1. The same spheres (tools::createLevelSetSphere)
// and world rays; OpenVDB's LevelSetRayIntersector (the installed 10.0) is run on each and held
// to the upstream expectations (1e-6), and celldda's zero crossing on the index-space ray (eye / s, dir / s:
// the grid's transform is a uniform scale s, and t is the same in both spaces) is checked:
//   - its crossing voxel, times and values against the oracle's tree reference, exactly;
//   - the refined hit against the sphere the grid samples (index centre float(C / s), radius
//     float(R / s)) within the bound refine_crossing states plus the values' error;
//   - the upstream's analytic hit time: on these rays through the sphere's centre the distance
//     to the surface is |t - t*| |d|, so |t - t*| |d| is within that same bound, plus the
//     shift between the world sphere and the sampled one (the floats of C / s and R / s).
// Both conventions (cell is where the samples sit: at the voxels' centres); double rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <openvdb/math/Ray.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/RayIntersector.h>

#include "celldda_openvdb/tree_view.hpp"
#include "support/level_set_spheres.hpp"
#include "support/zero_crossing_check.hpp"

namespace celldda {
namespace {

using openvdb::FloatGrid;
using RayT = openvdb::math::Ray<double>;
using Vec3T = RayT::Vec3Type;
using testing::CrossingTally;
using testing::Sphere;
using testing::SphereSpec;

Ray<double> index_ray(const RayT& world, double s) {
  return {{world.eye()[0] / s, world.eye()[1] / s, world.eye()[2] / s},
          {world.dir()[0] / s, world.dir()[1] / s, world.dir()[2] / s},
          world.t0(),
          world.t1()};
}

// One upstream case: OpenVDB's hit against its expectations, then celldda's crossing and hit.
// `expected_xyz` and `expected_time` are the upstream's; `exit` says the expected hit is where
// the ray leaves the sphere (t1 of ray.intersects), as for a ray that starts inside.
void check_case(const char* name, const SphereSpec& spec, const RayT& ray, const Vec3T& expected_xyz,
                double expected_time, bool exit = false) {
  const Sphere sphere(spec);
  openvdb::tools::LevelSetRayIntersector<FloatGrid> lsri(*sphere.grid);
  Vec3T xyz(0);
  openvdb::Real time = 0;
  EXPECT_TRUE(lsri.intersectsWS(ray, xyz, time)) << name;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(xyz[a], expected_xyz[a], 1e-6) << name << " OpenVDB axis " << a;
  EXPECT_NEAR(time, expected_time, 1e-6) << name << " OpenVDB time";
  double t0 = 0, t1 = 0;
  const openvdb::Vec3d centre(spec.centre[0], spec.centre[1], spec.centre[2]);
  EXPECT_TRUE(ray.intersects(centre, spec.radius, t0, t1)) << name;
  const double analytic = exit ? t1 : t0;
  EXPECT_NEAR(analytic, expected_time, 1e-6) << name << " analytic time";

  const auto view = vdb::view_of(*sphere.grid);
  const Ray<double> traced = index_ray(ray, spec.voxel_size);
  for (Convention convention : {Convention::cell, Convention::node}) {
    CrossingTally tally;
    const auto got = testing::check_crossing(view, sphere.grid->tree(), &sphere, traced, convention, tally);
    ASSERT_EQ(got.outcome, tree::CrossingOutcome::found) << name;
    ASSERT_TRUE(got.has_before) << name;
    EXPECT_EQ(tally.refined, 1) << name;
    const tree::RefinedHit hit = tree::refine_crossing(got, traced, convention);
    const double length = std::sqrt(traced.direction[0] * traced.direction[0] + traced.direction[1] * traced.direction[1] +
                                    traced.direction[2] * traced.direction[2]);
    // The sampled sphere is the world one moved by at most the roundings of C / s and R / s.
    const double shift = 0x1p-24 * (std::fabs(sphere.centre[0]) + std::fabs(sphere.centre[1]) +
                                    std::fabs(sphere.centre[2]) + sphere.radius);
    const double allowed = hit.bound + sphere.value_error() + shift + 0x1p-48 * (std::fabs(analytic) + 1) * length;
    const double off = std::fabs(hit.t - analytic) * length;
    std::printf("%s, %s: OpenVDB t %.9g, celldda voxel %d %d %d entered at %.9g, refined t %.9g (%.3g voxels "
                "from the analytic hit, bound %.3g)\n",
                name, convention == Convention::cell ? "cell" : "node", time, got.crossing.entry.ijk[0],
                got.crossing.entry.ijk[1], got.crossing.entry.ijk[2], got.crossing.entry.t_enter, hit.t, off, allowed);
    EXPECT_LE(off, allowed) << name;
  }
}

TEST(OpenVdbUpstreamLevelSetRayIntersector, AlongX) {
  const SphereSpec spec{5.0f, {20.0f, 0.0f, 0.0f}, 0.5f, 2.0f};
  check_case("along x", spec, RayT(Vec3T(2.0, 0.0, 0.0), Vec3T(1.0, 0.0, 0.0)), Vec3T(15, 0, 0), 13.0);
  check_case("along x, -0", spec, RayT(Vec3T(2.0, 0.0, 0.0), Vec3T(1.0, -0.0, -0.0)), Vec3T(15, 0, 0), 13.0);
}

TEST(OpenVdbUpstreamLevelSetRayIntersector, AlongYWithVoxelSizeOneAndAHalf) {
  const SphereSpec spec{5.0f, {0.0f, 20.0f, 0.0f}, 1.5f, 2.0f};
  check_case("along y", spec, RayT(Vec3T(0.0, -2.0, 0.0), Vec3T(0.0, 1.0, 0.0)), Vec3T(0, 15, 0), 17.0);
  check_case("along y, -0", spec, RayT(Vec3T(0.0, -2.0, 0.0), Vec3T(-0.0, 1.0, -0.0)), Vec3T(0, 15, 0), 17.0);
}

TEST(OpenVdbUpstreamLevelSetRayIntersector, AlongZ) {
  const SphereSpec spec{5.0f, {0.0f, 0.0f, 20.0f}, 1.0f, 3.0f};
  check_case("along z", spec, RayT(Vec3T(0.0, 0.0, 4.0), Vec3T(0.0, 0.0, 1.0)), Vec3T(0, 0, 15), 11.0);
  check_case("along z, -0", spec, RayT(Vec3T(0.0, 0.0, 4.0), Vec3T(-0.0, -0.0, 1.0)), Vec3T(0, 0, 15), 11.0);
  // Starting at t0 = 16, inside the sphere: the crossing is where the ray leaves it.
  check_case("along z from inside", spec, RayT(Vec3T(0.0, 0.0, 4.0), Vec3T(-0.0, -0.0, 1.0), 16.0),
             Vec3T(0, 0, 25), 21.0, true);
}

// The diagonal case: no axis-aligned answer; the upstream checks OpenVDB's hit against the
// analytic one, here celldda's refined hit is held to its bound of the sampled sphere.
TEST(OpenVdbUpstreamLevelSetRayIntersector, Diagonal) {
  const SphereSpec spec{5.0f, {10.0f, 10.0f, 10.0f}, 1.0f, 3.0f};
  const Sphere sphere(spec);
  Vec3T dir(1.0, 1.0, 1.0);
  dir.normalize();
  const RayT ray(Vec3T(0.0, 0.0, 0.0), dir);
  openvdb::tools::LevelSetRayIntersector<FloatGrid> lsri(*sphere.grid);
  Vec3T xyz(0);
  openvdb::Real time = 0;
  EXPECT_TRUE(lsri.intersectsWS(ray, xyz, time));
  double t0 = 0, t1 = 0;
  EXPECT_TRUE(ray.intersects(openvdb::Vec3d(10, 10, 10), 5.0, t0, t1));
  EXPECT_NEAR(t0, time, 1e-6);
  const auto view = vdb::view_of(*sphere.grid);
  for (Convention convention : {Convention::cell, Convention::node}) {
    CrossingTally tally;
    const auto got = testing::check_crossing(view, sphere.grid->tree(), &sphere, index_ray(ray, 1.0), convention, tally);
    EXPECT_EQ(got.outcome, tree::CrossingOutcome::found);
    EXPECT_EQ(tally.refined, 1);
  }
}

// The 1024^2 rays down z at the high-resolution sphere (voxel size 0.01, radius 500 voxels):
// the upstream holds OpenVDB's hits to 0.06 voxels; here every 8th ray on each axis is refined
// and held to its bound, and every 128th checked against the reference, both conventions.
TEST(OpenVdbUpstreamLevelSetRayIntersector, HighResolutionSphere) {
  const Sphere sphere(SphereSpec{5.0f, {10.0f, 10.0f, 20.0f}, 0.01f, 2.0f});
  const auto view = vdb::view_of(*sphere.grid);
  constexpr int width = 1024;
  const double dx = 20.0 / width;
  int hits = 0, misses = 0;
  double worst = 0;
  CrossingTally tally;
  for (int i = 0; i < width; i += 8)
    for (int j = 0; j < width; j += 8) {
      const RayT world(Vec3T(dx * i, dx * j, 0.0), Vec3T(0.0, 0.0, 1.0));
      const Ray<double> ray = index_ray(world, 0.01f);  // the grid's voxel size, a float
      for (Convention convention : {Convention::cell, Convention::node}) {
        if (i % 128 == 0 && j % 128 == 0) {
          testing::check_crossing(view, sphere.grid->tree(), &sphere, ray, convention, tally);
          if (::testing::Test::HasFailure()) return;
        }
        const auto got = tree::first_zero_crossing(view, ray, convention);
        if (got.outcome != tree::CrossingOutcome::found) {
          ++misses;
          continue;
        }
        ++hits;
        ASSERT_TRUE(got.has_before);
        const tree::RefinedHit hit = tree::refine_crossing(got, ray, convention);
        const std::array<double, 3> o{ray.origin[0], ray.origin[1], ray.origin[2]};
        const std::array<double, 3> d{ray.direction[0], ray.direction[1], ray.direction[2]};
        const std::array<double, 3> p{o[0] + hit.t * d[0], o[1] + hit.t * d[1], o[2] + hit.t * d[2]};
        const double allowed = hit.bound + sphere.value_error() + sphere.distance_rounding(o, d, hit.t);
        const double distance = std::fabs(sphere.distance(p));
        ASSERT_LE(distance, allowed) << testing::ray_text(ray);
        worst = std::max(worst, distance);
      }
    }
  std::printf("%d hits, %d misses, farthest refined hit %.3g voxels from the surface; %d checked against the "
              "reference\n",
              hits, misses, worst, tally.rays);
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 1000);
  EXPECT_GT(tally.found, 5);
}

// testMissedIntersections: a ray that meets the sphere's bounding box but not the sphere.
TEST(OpenVdbUpstreamLevelSetRayIntersector, MissedIntersections) {
  const Sphere sphere(SphereSpec{10.0f, {0.0f, 0.0f, 0.0f}, 1.0f, 3.0f});
  openvdb::tools::LevelSetRayIntersector<FloatGrid> lsri(*sphere.grid);
  const RayT ray(Vec3T(12.0, 12.0, 12.0), Vec3T(-2.0, -2.0, 3.0).unit());
  openvdb::Real time = 42.0;
  EXPECT_FALSE(lsri.intersectsIS(ray, time));
  // The head's test also expects `time` untouched by a miss; the installed OpenVDB 10.0 writes
  // it anyway (fixed upstream after 10.0), so that part is printed, not asserted.
  std::printf("OpenVDB %s: time after a miss %g (the head's test expects 42)\n", openvdb::getLibraryVersionString(), time);
  const auto view = vdb::view_of(*sphere.grid);
  for (Convention convention : {Convention::cell, Convention::node}) {
    CrossingTally tally;
    const auto got = testing::check_crossing(view, sphere.grid->tree(), &sphere, index_ray(ray, 1.0), convention, tally);
    EXPECT_EQ(got.outcome, tree::CrossingOutcome::none);
    EXPECT_EQ(tally.none, 1);
  }
}

}  // namespace
}  // namespace celldda
