// Ray hits on a PointDataGrid's points (celldda_openvdb/point_data_hits.hpp) against the brute
// force of tests/support/point_hits_check.hpp. The reference balls are read from the grid with
// OpenVDB's own API (tests/support/point_data_reference.hpp) and their centres T + s (v + w)
// formed exactly by the CORE reference of oracle/points: nothing of the adapter's reading or of
// grid_point_center.hpp is used. Every position codec OpenVDB has for
// Vec3f; radii uniform and from a "pscale" attribute; maps uniform, anisotropic, translated;
// each set through both lookups, the grid's buckets and the ball lists, each through both
// walks, tree and flat.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointAttribute.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/points/point_hits.hpp"
#include "celldda_openvdb/point_data_hits.hpp"
#include "support/boundary_coordinates.hpp"
#include "support/boundary_rays.hpp"
#include "support/point_data_reference.hpp"
#include "support/point_hits_check.hpp"

namespace celldda::vdb {
namespace {

namespace math = ::openvdb::math;
namespace pts = ::openvdb::points;

struct MapCase {
  std::string name;
  math::Transform::Ptr transform;
  std::array<double, 3> translation;  // T: world of index 0
  std::array<double, 3> scale;        // s
};

std::vector<MapCase> transforms() {
  std::vector<MapCase> setups;
  setups.push_back({"voxel 1", math::Transform::createLinearTransform(1.0), {0, 0, 0}, {1, 1, 1}});
  setups.push_back({"voxel 0.1", math::Transform::createLinearTransform(0.1), {0, 0, 0}, {0.1, 0.1, 0.1}});
  setups.push_back({"scale (0.3, 0.25, 0.7) translate (1.5, -2, 0.05)",
                    math::Transform::Ptr(new math::Transform(math::MapBase::Ptr(new math::ScaleTranslateMap(
                        math::Vec3d(0.3, 0.25, 0.7), math::Vec3d(1.5, -2, 0.05))))),
                    {1.5, -2, 0.05},
                    {0.3, 0.25, 0.7}});
  return setups;
}

// Coordinates near the boundaries, the grid rounding each to its codec. Not 2^-40 from a voxel
// centre, as the PointIndexGrid tests go: OpenVDB stores such an offset as a float carrying
// the rounding noise of (x - T) / s, whose product with s has bits below 2^-112, and the set is
// refused (position_too_fine, tested below; contract section 13).
constexpr std::array<double, 6> offsets{0, 0x1p-20, -0x1p-20, 0x1p-9, -0x1p-9, 0.25};

double boundary_index_coordinate(std::mt19937_64& random) {
  return testing::boundary_index_coordinate(random, offsets);
}

struct Scene {
  std::vector<::openvdb::Vec3d> positions;  // world, before the codec rounds them
  std::vector<float> radii;                 // empty: uniform
  double uniform_radius = 0;
};

Scene random_scene(std::mt19937_64& random, const MapCase& setup) {
  Scene scene;
  const int count = 20 + static_cast<int>(random() % 150);
  for (int n = 0; n < count; ++n) {
    ::openvdb::Vec3d p;
    for (int a = 0; a < 3; ++a) p[a] = setup.translation[a] + setup.scale[a] * boundary_index_coordinate(random);
    scene.positions.push_back(p);
  }
  const double radii[] = {0, 0x1p-20, 0.1, 0.5, 1, 2.5};  // in voxels
  if (random() % 2) {
    scene.uniform_radius = radii[random() % 6] * setup.scale[0];
  } else {
    for (int n = 0; n < count; ++n) scene.radii.push_back(static_cast<float>(radii[random() % 6] * setup.scale[0]));
  }
  return scene;
}

// The grid of a scene with the position codec Codec, and "pscale" when the radii are per point.
template <class Codec>
pts::PointDataGrid::Ptr grid_of(const Scene& scene, const math::Transform& transform) {
  const pts::PointAttributeVector<::openvdb::Vec3d> wrapper(scene.positions);
  const auto index = ::openvdb::tools::createPointIndexGrid<::openvdb::tools::PointIndexGrid>(wrapper, transform);
  auto grid = pts::createPointDataGrid<Codec, pts::PointDataGrid>(*index, wrapper, transform);
  if (!scene.radii.empty()) {
    pts::appendAttribute<float>(grid->tree(), "pscale");
    pts::populateAttribute(grid->tree(), index->tree(), "pscale", pts::PointAttributeVector<float>(scene.radii));
  }
  return grid;
}

Ray<double> random_ray(std::mt19937_64& random, const Scene& scene, const MapCase& setup) {
  std::array<double, 3> origin{};
  for (int a = 0; a < 3; ++a) origin[a] = setup.translation[a] + setup.scale[a] * boundary_index_coordinate(random);
  return testing::boundary_ray(random, origin, scene.positions);
}

struct Tally {
  std::uint64_t rays = 0, hits = 0, rays_hit = 0, sets = 0, tails = 0;
};

template <class Codec>
void check_codec(const char* codec, std::mt19937_64& random, Tally& tally) {
  for (const MapCase& setup : transforms())
    for (int trial = 0; trial < 8; ++trial) {
      const Scene scene = random_scene(random, setup);
      const pts::PointDataGrid::Ptr grid = grid_of<Codec>(scene, *setup.transform);
      const PointDataRadii radii{scene.uniform_radius, scene.radii.empty() ? "" : "pscale"};
      const PointDataSpheres buckets(*grid, radii, PointLookup::grid_buckets);
      const PointDataSpheres lists(*grid, radii, PointLookup::ball_lists);
      const std::string where = std::string(codec) + ", " + setup.name + ", trial " + std::to_string(trial);
      ASSERT_EQ(buckets.error(), PointSetError::none) << where << ": " << describe(buckets.error());
      ASSERT_EQ(lists.error(), PointSetError::none) << where << ": " << describe(lists.error());
      ASSERT_EQ(lists.lookup(), PointLookup::ball_lists);
      const std::vector<oracle::points::Ball> balls = testing::point_data_reference_balls(
          *grid, scene.uniform_radius, scene.radii.empty() ? "" : "pscale");
      ASSERT_EQ(buckets.point_count(), balls.size()) << where;
      ASSERT_EQ(balls.size(), scene.positions.size()) << where;
      for (std::uint64_t n = 0; n < balls.size(); ++n) tally.tails += points::has_center_tail(buckets.ball(n));
      ++tally.sets;
      for (int r = 0; r < 25; ++r) {
        const Ray<double> ray = random_ray(random, scene, setup);
        SCOPED_TRACE(where + ", ray " + testing::hex_ray(ray));
        const testing::PointHitsCheck check = testing::check_point_hits(buckets.scene(PointWalk::tree), balls, ray);
        ASSERT_EQ(check.difference, "") << "grid buckets, tree walk";
        ASSERT_EQ(testing::check_point_hits(buckets.scene(PointWalk::flat), balls, ray).difference, "")
            << "grid buckets, flat walk";
        ASSERT_EQ(testing::check_point_hits(lists.scene(PointWalk::tree), balls, ray).difference, "")
            << "ball lists, tree walk";
        ASSERT_EQ(testing::check_point_hits(lists.scene(PointWalk::flat), balls, ray).difference, "")
            << "ball lists, flat walk";
        ++tally.rays;
        tally.hits += check.expected.size();
        tally.rays_hit += !check.expected.empty();
      }
    }
}

TEST(PointDataHits, EveryCodecMatchesTheBruteForce) {
  const std::uint64_t seed = 20261219;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  ::openvdb::initialize();
  Tally tally;
  check_codec<pts::NullCodec>("float", random, tally);
  check_codec<pts::TruncateCodec>("half", random, tally);
  check_codec<pts::FixedPointCodec<false, pts::PositionRange>>("16-bit fixed point", random, tally);
  check_codec<pts::FixedPointCodec<true, pts::PositionRange>>("8-bit fixed point", random, tally);
  std::printf("%llu sets, %llu rays, %llu hit something, %llu hits, %llu points with a tail\n",
              static_cast<unsigned long long>(tally.sets), static_cast<unsigned long long>(tally.rays),
              static_cast<unsigned long long>(tally.rays_hit), static_cast<unsigned long long>(tally.hits),
              static_cast<unsigned long long>(tally.tails));
  EXPECT_GT(tally.rays_hit, tally.rays / 4);  // the rays meet points, and often more than one
  EXPECT_GT(tally.hits, tally.rays_hit);
  EXPECT_GT(tally.tails, 0u);                 // centres that no double holds were traced
}

// A small grid of one point per given world position, float positions.
pts::PointDataGrid::Ptr small_grid(const std::vector<::openvdb::Vec3d>& positions, const math::Transform& transform) {
  return pts::createPointDataGrid<pts::NullCodec, pts::PointDataGrid>(positions, transform);
}

TEST(PointDataHits, TheFirstHitReportsTheExactEntry) {
  ::openvdb::initialize();
  const auto transform = math::Transform::createLinearTransform(0.1);
  // Two balls of radius 0.05 on the x axis at 0.3 and 0.7 (rounded by the float codec).
  const auto grid = small_grid({{0.3, 0, 0}, {0.7, 0, 0}}, *transform);
  const PointDataSpheres spheres(*grid, PointDataRadii{0.05, ""});
  ASSERT_EQ(spheres.error(), PointSetError::none);
  const Ray<double> ray{{-1, 0, 0}, {1, 0, 0}, 0, 10};
  const auto first = points::first_hit(spheres.scene(), ray);
  ASSERT_TRUE(first.has_value());
  const points::Sphere ball = spheres.ball(first->id);
  EXPECT_NEAR(ball.center[0], 0.3, 1e-7);
  EXPECT_NEAR(first->t, 1.25, 1e-7);
  const auto never = points::first_hit(spheres.scene(), Ray<double>{{-1, 1, 0}, {1, 0, 0}, 0, 10});
  EXPECT_FALSE(never.has_value());
}

// Four threads query one set at once (each query its own cursor): every answer is the one a
// single thread gets.
TEST(PointDataHits, ThreadsShareOneSet) {
  ::openvdb::initialize();
  std::mt19937_64 random(20261220);
  const MapCase setup = transforms()[2];
  Scene scene = random_scene(random, setup);
  scene.radii.clear();
  scene.uniform_radius = setup.scale[0];
  const pts::PointDataGrid::Ptr grid = grid_of<pts::NullCodec>(scene, *setup.transform);
  const PointDataSpheres spheres(*grid, PointDataRadii{scene.uniform_radius, ""});
  ASSERT_EQ(spheres.error(), PointSetError::none);
  std::vector<Ray<double>> rays;
  for (int r = 0; r < 400; ++r) rays.push_back(random_ray(random, scene, setup));
  const auto answers = [&] {
    std::vector<std::int64_t> ids;
    for (const Ray<double>& ray : rays) {
      const auto hit = points::first_hit(spheres.scene(), ray);
      ids.push_back(hit ? static_cast<std::int64_t>(hit->id) : -1);
    }
    return ids;
  };
  const std::vector<std::int64_t> serial = answers();
  std::vector<std::vector<std::int64_t>> parallel(4);
  std::vector<std::thread> threads;
  for (auto& result : parallel) threads.emplace_back([&result, &answers] { result = answers(); });
  for (std::thread& t : threads) t.join();
  for (const auto& result : parallel) EXPECT_EQ(result, serial);
  EXPECT_GT(std::count_if(serial.begin(), serial.end(), [](std::int64_t id) { return id >= 0; }), 100);
}

TEST(PointDataHits, RefusesWhatItCannotTrace) {
  ::openvdb::initialize();
  const auto transform = math::Transform::createLinearTransform(0.1);
  const auto grid = small_grid({{0.3, 0, 0}, {0.72, 0.1, -0.4}}, *transform);
  EXPECT_EQ(PointDataSpheres(*grid, PointDataRadii{0.05, "pscale"}).error(), PointSetError::no_radius_attribute);
  pts::appendAttribute<std::int32_t>(grid->tree(), "id");
  EXPECT_EQ(PointDataSpheres(*grid, PointDataRadii{0.05, "id"}).error(), PointSetError::no_radius_attribute);
  EXPECT_EQ(PointDataSpheres(*grid, PointDataRadii{-1, ""}).error(), PointSetError::radius_outside_domain);
  EXPECT_EQ(PointDataSpheres(*grid, PointDataRadii{1e6, ""}).error(), PointSetError::reach_too_large);
  pts::appendAttribute<float>(grid->tree(), "pscale", -0.5f);
  EXPECT_EQ(PointDataSpheres(*grid, PointDataRadii{0, "pscale"}).error(), PointSetError::radius_outside_domain);

  // An offset whose only bit lies at 2^-100: with a voxel of 0.1 the exact position needs bits
  // near 2^-156, outside the exact predicates' domain.
  auto leaf = grid->tree().beginLeaf();
  pts::AttributeWriteHandle<::openvdb::Vec3f> positions(leaf->attributeArray("P"));
  positions.set(0, ::openvdb::Vec3f(0x1p-100f, 0, 0));
  EXPECT_EQ(PointDataSpheres(*grid, PointDataRadii{0.05, ""}).error(), PointSetError::position_too_fine);
  positions.set(0, ::openvdb::Vec3f(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  EXPECT_EQ(PointDataSpheres(*grid, PointDataRadii{0.05, ""}).error(), PointSetError::point_outside_domain);

  const auto frustum = math::Transform::createFrustumTransform(
      ::openvdb::BBoxd(::openvdb::Vec3d(0, 0, 0), ::openvdb::Vec3d(10, 10, 10)), 0.5, 1.0, 1.0);
  const auto curved = small_grid({{0.3, 0, 0}}, *transform);
  curved->setTransform(frustum);
  const PointDataSpheres refused(*curved, PointDataRadii{0.05, ""});
  EXPECT_EQ(refused.error(), PointSetError::map_not_axis_aligned);
  EXPECT_EQ(refused.map_error(), world::MapError::not_linear);
}

}  // namespace
}  // namespace celldda::vdb
