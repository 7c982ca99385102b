// Hand cases of the PointIndexGrid point queries: the seed's clipped sphere (a ball reaching
// into the neighbouring cell that the ray passes), ties by index, a ray starting inside, a
// tangent ray, a zero radius, early stops, and every refusal with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/points/point_hits.hpp"
#include "celldda_openvdb/point_index_hits.hpp"
#include "support/point_list.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"

namespace celldda::vdb {

namespace {

// A hand case's lookup and walk.
struct Setting {
  PointLookup lookup;
  PointWalk walk;
};

// How gtest names a case's setting in ctest's test names (found by argument-dependent lookup).
[[maybe_unused]] void PrintTo(const Setting& setting, std::ostream* out) {
  *out << (setting.lookup == PointLookup::ball_lists ? "ball lists" : "grid buckets") << ", "
       << (setting.walk == PointWalk::flat ? "flat" : "tree") << " walk";
}

using testing::PointList;

// A point set with its grid and spheres, voxel size 1 unless given.
struct Fixture {
  PointList points;
  std::vector<double> radii;
  ::openvdb::tools::PointIndexGrid::Ptr grid;
  std::optional<PointIndexSpheres<PointList>> spheres;

  Fixture(std::vector<::openvdb::Vec3R> positions, PointRadii radii_in,
          ::openvdb::math::Transform::Ptr transform = ::openvdb::math::Transform::createLinearTransform(1.0)) {
    ::openvdb::initialize();
    points.positions = std::move(positions);
    grid = ::openvdb::tools::createPointIndexGrid<::openvdb::tools::PointIndexGrid>(points, *transform);
    spheres.emplace(*grid, points, radii_in);
  }
  Fixture(std::vector<::openvdb::Vec3R> positions, PointRadii radii_in, Setting setting)
      : walk(setting.walk) {
    ::openvdb::initialize();
    points.positions = std::move(positions);
    grid = ::openvdb::tools::createPointIndexGrid<::openvdb::tools::PointIndexGrid>(
        points, *::openvdb::math::Transform::createLinearTransform(1.0));
    spheres.emplace(*grid, points, radii_in, setting.lookup);
  }

  /// The spheres' scene through this fixture's walk.
  auto scene() const { return spheres->scene(walk); }

  PointWalk walk = PointWalk::automatic;
};

// The hit cases run through both lookups, each through both walks.
class PointIndexCases : public ::testing::TestWithParam<Setting> {};
INSTANTIATE_TEST_SUITE_P(Lookups, PointIndexCases,
                         ::testing::Values(Setting{PointLookup::grid_buckets, PointWalk::tree},
                                           Setting{PointLookup::grid_buckets, PointWalk::flat},
                                           Setting{PointLookup::ball_lists, PointWalk::tree},
                                           Setting{PointLookup::ball_lists, PointWalk::flat}),
                         [](const ::testing::TestParamInfo<Setting>& case_info) {
                           return std::string(case_info.param.lookup == PointLookup::ball_lists ? "BallLists" : "GridBuckets") +
                                  (case_info.param.walk == PointWalk::flat ? "Flat" : "Tree");
                         });

TEST_P(PointIndexCases, ABallReachingIntoTheNextCellIsHit) {
  // The ball of radius 0.4 at x = 0.45 lies in cell 0 and reaches x = 0.85; the ray at x = 0.8
  // passes only cells with i = 1 (the seed's figure: a node DDA on cell 1's points clips it).
  Fixture f({{0.45, 0, 0}}, PointRadii{0.4}, GetParam());
  ASSERT_EQ(f.spheres->error(), PointSetError::none);
  const Ray<double> ray{{0.8, -5, 0}, {0, 1, 0}, 0, 10};
  const std::optional<points::PointHit> hit = points::first_hit(f.scene(), ray);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 0u);
  EXPECT_TRUE(oracle::points::is_rounded_entry_time(ray, {{0.45, 0, 0}, 0.4}, hit->t));
  EXPECT_NEAR(hit->t, 5 - std::sqrt(0.4 * 0.4 - 0.35 * 0.35), 1e-12);  // a sanity value only
}

TEST_P(PointIndexCases, ABallFoundLaterButEnteredFirstWithinTheBestsRoundingWins) {
  // Along x from 0: ball 0 (centre 4.25, voxel 4) is entered at 4 + 2^-50 + 2^-52, ball 1
  // (centre 5, voxel 5) at 4 + 2^-50 + 2^-53, truly first; both round to 4 + 2^-50. Where the
  // walk tests ball 0 first (the grid buckets' order), ball 1 is entered after the best's
  // rounded time and before its exact one: a first hit that tests later balls only up to the
  // best's rounded time misses it.
  const std::vector<double> radii{0.25 - 0x1p-50 - 0x1p-52, 1 - 0x1p-50 - 0x1p-53};
  Fixture f({{4.25, 0, 0}, {5, 0, 0}}, PointRadii{0, &radii}, GetParam());
  ASSERT_EQ(f.spheres->error(), PointSetError::none);
  const Ray<double> ray{{0, 0, 0}, {1, 0, 0}, 0, 10};
  const std::optional<points::PointHit> hit = points::first_hit(f.scene(), ray);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 1u);
  EXPECT_EQ(hit->t, 4 + 0x1p-50);
  std::vector<std::uint64_t> order;
  ASSERT_TRUE(points::for_each_hit(f.scene(), ray, [&](const points::PointHit& h) {
    order.push_back(h.id);
    return true;
  }).ok());
  EXPECT_EQ(order, (std::vector<std::uint64_t>{1, 0}));
}

TEST_P(PointIndexCases, EqualEntryTimesGoToTheSmallerIndex) {
  Fixture f({{3, 0.25, 0}, {-2, 0, 0}, {3, 0.25, 0}, {3, -0.25, 0}}, PointRadii{0.5}, GetParam());
  const Ray<double> ray{{0, 0, 0}, {1, 0, 0}, 0, 10};
  // Points 0, 2 and 3 are entered at the same time, 3 - sqrt(0.1875); point 1 lies behind.
  const std::optional<points::PointHit> hit = points::first_hit(f.scene(), ray);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 0u);
  std::vector<std::uint64_t> all;
  ASSERT_TRUE(points::for_each_hit(f.scene(), ray, [&](const points::PointHit& h) {
                all.push_back(h.id);
                return true;
              }).ok());
  EXPECT_EQ(all, (std::vector<std::uint64_t>{0, 2, 3}));
}

TEST_P(PointIndexCases, ARayStartingInsideHitsAtT0) {
  Fixture f({{1, 1, 1}}, PointRadii{0.75}, GetParam());
  const Ray<double> ray{{1.5, 1, 1}, {0, 0, -1}, 0.125, 10};
  const std::optional<points::PointHit> hit = points::first_hit(f.scene(), ray);
  ASSERT_TRUE(hit);
  EXPECT_TRUE(hit->inside_at_t0);
  EXPECT_EQ(hit->t, 0.125);
  EXPECT_EQ(hit->position, (std::array<double, 3>{1.5, 1, 0.875}));
}

TEST_P(PointIndexCases, ATangentRayHitsAtItsOnePoint) {
  Fixture f({{0, 1, 0}}, PointRadii{1}, GetParam());
  const Ray<double> ray{{-5, 0, 0}, {1, 0, 0}, 0, 10};
  const std::optional<points::PointHit> hit = points::first_hit(f.scene(), ray);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->t, 5);
  EXPECT_EQ(hit->position, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(hit->normal, (std::array<double, 3>{0, -1, 0}));
  // 2^-40 below the tangent the ray misses.
  EXPECT_FALSE(points::first_hit(f.scene(), Ray<double>{{-5, -0x1p-40, 0}, {1, 0, 0}, 0, 10}));
}

TEST_P(PointIndexCases, AZeroRadiusPointOnTheRayIsHit) {
  Fixture f({{2, 0.5, 0.5}}, PointRadii{0}, GetParam());
  const Ray<double> ray{{0, 0.5, 0.5}, {1, 0, 0}, 0, 10};
  const std::optional<points::PointHit> hit = points::first_hit(f.scene(), ray);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->t, 2);
  EXPECT_EQ(hit->normal, (std::array<double, 3>{-1, 0, 0}));  // -d / |d| for a zero radius
}

TEST_P(PointIndexCases, PerPointRadiiGrowTheReachByTheLargest) {
  Fixture f({{0, 0, 0}, {10, 0, 0}}, PointRadii{}, GetParam());
  const std::vector<double> radii{0.25, 2.5};
  PointIndexSpheres<PointList> spheres(*f.grid, f.points, PointRadii{0, &radii}, GetParam().lookup);
  ASSERT_EQ(spheres.error(), PointSetError::none);
  EXPECT_EQ(spheres.max_radius(), 2.5);
  EXPECT_EQ(spheres.reach(), (std::array<std::int64_t, 3>{3, 3, 3}));
  // The ray passes 2.25 voxels beside point 1: only its large ball reaches it.
  const std::optional<points::PointHit> hit =
      points::first_hit(spheres.scene(GetParam().walk), Ray<double>{{-3, 2.25, 0}, {1, 0, 0}, 0, 20});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 1u);
}

TEST_P(PointIndexCases, SinksStopAndAnyHitStopsAtTheFirstFound) {
  Fixture f({{1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, PointRadii{0.25}, GetParam());
  const Ray<double> ray{{0, 0, 0}, {1, 0, 0}, 0, 10};
  int reported = 0;
  const points::PointQueryStatus status =
      points::for_each_hit(f.scene(), ray, [&](const points::PointHit&) {
        ++reported;
        return false;
      });
  EXPECT_TRUE(status.ok());
  EXPECT_TRUE(status.stopped);
  EXPECT_EQ(reported, 1);
  points::PointQueryStatus any_status;
  EXPECT_TRUE(points::any_hit(f.scene(), ray, &any_status));
  EXPECT_EQ(any_status.points_tested, 1u);
  EXPECT_FALSE(any_status.stopped);
}

TEST_P(PointIndexCases, APointTheGridDoesNotHoldIsNeverHit) {
  Fixture f({{1, 0, 0}, {2, 0, 0}}, PointRadii{0.25}, GetParam());
  PointList more = f.points;  // the grid holds indices 0 and 1 only
  more.positions.emplace_back(3, 0, 0);
  const PointIndexSpheres<PointList> spheres(*f.grid, more, PointRadii{0.25}, GetParam().lookup);
  ASSERT_EQ(spheres.error(), PointSetError::none);
  std::vector<std::uint64_t> all;
  ASSERT_TRUE(points::for_each_hit(spheres.scene(GetParam().walk), Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, 10},
                                   [&](const points::PointHit& h) {
                                     all.push_back(h.id);
                                     return true;
                                   })
                  .ok());
  EXPECT_EQ(all, (std::vector<std::uint64_t>{0, 1}));
}

TEST_P(PointIndexCases, AnEmptySetHasNoHits) {
  Fixture f({}, PointRadii{1}, GetParam());
  ASSERT_EQ(f.spheres->error(), PointSetError::none);
  points::PointQueryStatus status;
  EXPECT_FALSE(points::first_hit(f.scene(), Ray<double>{{0, 0, 0}, {1, 1, 1}, 0, 100}, &status));
  EXPECT_TRUE(status.ok());
  EXPECT_EQ(status.points_tested, 0u);
}

TEST_P(PointIndexCases, RaysOutsideTheDomainAreRefused) {
  Fixture f({{1, 0, 0}}, PointRadii{0.5}, GetParam());
  points::PointQueryStatus status;
  EXPECT_FALSE(points::first_hit(f.scene(),
                                 Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, INFINITY}, &status));
  EXPECT_EQ(status.ray_error, points::SphereError::non_finite);
  EXPECT_FALSE(points::any_hit(f.scene(), Ray<double>{{0, 0, 0}, {0, 0, 0}, 0, 1}, &status));
  EXPECT_EQ(status.ray_error, points::SphereError::zero_direction);
  EXPECT_FALSE(points::for_each_hit(f.scene(), Ray<double>{{0, 0, 0}, {1, 0, 0}, 2, 1},
                                    [](const points::PointHit&) { return true; })
                   .ok());
}

TEST(PointIndexWalkChoice, TheAutomaticWalkIsFlatWhereTheLeavesFillTheirBox) {
  // Two points a hundred voxels apart: two leaves of a box of 13 x 1 x 1 leaf blocks.
  Fixture apart({{0, 0, 0}, {100, 0, 0}}, PointRadii{0.25});
  EXPECT_DOUBLE_EQ(apart.spheres->leaf_fill(), 2.0 / 13);
  EXPECT_EQ(apart.spheres->scene().walk, points::CellWalk::tree);
  // A point in every leaf of a 2 x 2 x 2 block of leaves, and one empty leaf of 3 x 3 x 1.
  Fixture full({{1, 1, 1}, {9, 1, 1}, {1, 9, 1}, {9, 9, 1}, {1, 1, 9}, {9, 1, 9}, {1, 9, 9}, {9, 9, 9}},
               PointRadii{0.25});
  EXPECT_DOUBLE_EQ(full.spheres->leaf_fill(), 1);
  EXPECT_EQ(full.spheres->scene().walk, points::CellWalk::flat);
  Fixture most({{1, 1, 1}, {9, 1, 1}, {17, 1, 1}, {1, 9, 1}, {9, 9, 1}, {17, 9, 1}, {1, 17, 1}, {9, 17, 1}},
               PointRadii{0.25});
  EXPECT_DOUBLE_EQ(most.spheres->leaf_fill(), 8.0 / 9);
  EXPECT_EQ(most.spheres->scene().walk, points::CellWalk::flat);
  // Five leaves of a 2 x 2 x 2 block: below the limit of 3/4, where the tree walk is the faster.
  Fixture five({{1, 1, 1}, {9, 1, 1}, {1, 9, 1}, {9, 9, 1}, {1, 1, 9}}, PointRadii{0.25});
  EXPECT_DOUBLE_EQ(five.spheres->leaf_fill(), 5.0 / 8);
  EXPECT_EQ(five.spheres->scene().walk, points::CellWalk::tree);
  // Asked for, either walk is given.
  EXPECT_EQ(full.spheres->scene(PointWalk::tree).walk, points::CellWalk::tree);
  EXPECT_EQ(apart.spheres->scene(PointWalk::flat).walk, points::CellWalk::flat);
  // An empty set has no leaves: the tree walk, which ends at once.
  EXPECT_EQ(Fixture({}, PointRadii{1}).spheres->scene().walk, points::CellWalk::tree);
}

// Cubes of 8 x 8 x 8 cells, one a ball, eight cells apart: `balls` of them.
std::vector<points::BallBox> disjoint_cubes(int balls) {
  std::vector<points::BallBox> boxes;
  for (int n = 0; n < balls; ++n) {
    const Index3 lo{8 * (n % 32), 8 * (n / 32 % 32), 8 * (n / 1024)};
    boxes.push_back({static_cast<std::uint64_t>(n), points::CellBox{lo, {lo[0] + 7, lo[1] + 7, lo[2] + 7}}});
  }
  return boxes;
}

TEST(BallListLookAhead, OnlyListsOfAtLeastTheThresholdLookAhead) {
  ::openvdb::initialize();
  const BallListTree small(disjoint_cubes(10));
  EXPECT_LT(small.bytes(), BallListTree::look_ahead_bytes);
  EXPECT_FALSE(small.looks_ahead());
  EXPECT_FALSE(BallListTree::Cursor(small).looks_ahead());
  // 2048 cubes: 1M listing cells, each a count and a listing of 8 bytes: 16.8 MB, and the tree.
  const BallListTree large(disjoint_cubes(2048));
  EXPECT_GE(large.bytes(), BallListTree::look_ahead_bytes);
  EXPECT_TRUE(large.looks_ahead());
  EXPECT_TRUE(BallListTree::Cursor(large).looks_ahead());
  // The adapters' cursors ask the lists, and never look ahead on the grid's buckets.
  Fixture lists({{1, 1, 1}, {9, 1, 1}}, PointRadii{0.25}, Setting{PointLookup::ball_lists, PointWalk::flat});
  Fixture buckets({{1, 1, 1}, {9, 1, 1}}, PointRadii{0.25}, Setting{PointLookup::grid_buckets, PointWalk::flat});
  ASSERT_NE(lists.spheres->lists(), nullptr);
  EXPECT_FALSE(lists.spheres->cursor().looks_ahead());
  EXPECT_FALSE(buckets.spheres->cursor().looks_ahead());
}

TEST(PointIndexCaseRefusals, PointSetsThatCannotBeTracedSayWhy) {
  namespace math = ::openvdb::math;
  {
    math::Transform::Ptr rotated = math::Transform::createLinearTransform(1.0);
    rotated->preRotate(0.5, math::Z_AXIS);
    Fixture f({{1, 0, 0}}, PointRadii{0.5}, rotated);
    EXPECT_EQ(f.spheres->error(), PointSetError::map_not_axis_aligned);
    EXPECT_EQ(f.spheres->map_error(), world::MapError::not_axis_aligned);
  }
  EXPECT_EQ(Fixture({{1, 0, 0}}, PointRadii{-1}).spheres->error(), PointSetError::radius_outside_domain);
  EXPECT_EQ(Fixture({{1, 0, 0}}, PointRadii{NAN}).spheres->error(), PointSetError::radius_outside_domain);
  {
    const std::vector<double> two{1, 1};
    Fixture f({{1, 0, 0}}, PointRadii{});
    EXPECT_EQ(PointIndexSpheres<PointList>(*f.grid, f.points, PointRadii{0, &two}).error(),
              PointSetError::radius_count);
  }
  EXPECT_EQ(Fixture({{0x1p-70, 0, 0}}, PointRadii{1}).spheres->error(),
            PointSetError::point_outside_domain);
  EXPECT_EQ(Fixture({{1, 0, 0}}, PointRadii{5000}).spheres->error(), PointSetError::reach_too_large);
  {
    // 4100 balls reaching 81^3 cells each: over 2^32 slots (a listing and at most one count a
    // cell reached), refused before anything is built.
    std::vector<::openvdb::Vec3R> many;
    for (int n = 0; n < 4100; ++n) many.emplace_back(n % 16, n / 16 % 16, n / 256);
    EXPECT_EQ(Fixture(many, PointRadii{40}, Setting{PointLookup::ball_lists, PointWalk::automatic}).spheres->error(),
              PointSetError::too_many_listings);
  }
  // A ball reaching 5^3 cells: more than 27 listings a point, so automatic takes the buckets.
  EXPECT_EQ(Fixture({{1, 0, 0}}, PointRadii{2}).spheres->lookup(), PointLookup::grid_buckets);
  EXPECT_EQ(Fixture({{1, 0, 0}}, PointRadii{0.5}).spheres->lookup(), PointLookup::ball_lists);
  {
    Fixture f({{1, 0, 0}, {2, 0, 0}}, PointRadii{1});
    PointList fewer;
    fewer.positions = {{1, 0, 0}};
    EXPECT_EQ(PointIndexSpheres<PointList>(*f.grid, fewer, PointRadii{1}).error(),
              PointSetError::index_out_of_range);
  }
  for (PointSetError e : {PointSetError::map_not_axis_aligned, PointSetError::index_out_of_range,
                          PointSetError::radius_count, PointSetError::point_outside_domain,
                          PointSetError::radius_outside_domain, PointSetError::cell_out_of_range,
                          PointSetError::reach_too_large, PointSetError::too_many_listings})
    EXPECT_STRNE(describe(e), describe(PointSetError::none));
}

}  // namespace
}  // namespace celldda::vdb
