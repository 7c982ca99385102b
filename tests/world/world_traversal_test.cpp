// The flat exact world traversal (celldda/world/world_dda.hpp, contract section 10) against
// the oracle's own world traversal, which traces the exact rational index-space line
// (o - T) / s + t d / s and never calls the library: seeded random anisotropic maps (negative
// scales included), both conventions and precisions, levels 0 and 2; ties in world space; huge
// times and far origins; rays whose world boundaries are no doubles, where transforming the ray
// to index space first (what OpenVDB's worldToIndex does) gives other answers; rejections.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "celldda/trace.hpp"
#include "celldda/world/axis_map.hpp"
#include "celldda/world/world_dda.hpp"
#include "support/trace_list.hpp"
#include "world/world_support.hpp"

namespace celldda {
namespace {

using testing::axis_map;
using testing::differs_from_oracle;
using testing::world_list;

// OpenVDB's ScaleTranslateMap::applyInverseMap and applyInverseJacobian: (x - T) * (1 / s) and
// d * (1 / s), in double, then the ray's precision.
template <class T>
Ray<T> naive_index_ray(const Ray<T>& ray, const world::AxisMap& map) {
  Ray<T> index = ray;
  for (int a = 0; a < 3; ++a) {
    const double inverse = 1.0 / map.scale()[a];
    index.origin[a] = static_cast<T>((double(ray.origin[a]) - map.translation()[a]) * inverse);
    index.direction[a] = static_cast<T>(double(ray.direction[a]) * inverse);
  }
  return index;
}

template <class T>
void check_random_maps(std::uint64_t seed, int maps, int rays_per_map) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uint64_t entries = 0, ties = 0, fallbacks = 0;
  for (int i = 0; i < maps; ++i) {
    const world::AxisMap map = testing::random_map(random);
    for (int j = 0; j < rays_per_map; ++j) {
      const Ray<T> ray = testing::random_world_ray<T>(random, map);
      for (Convention convention : {Convention::cell, Convention::node}) {
        for (unsigned level : {0u, 2u}) {
          const Grid grid{convention, level};
          const auto list = world_list(ray, map, grid);
          ASSERT_EQ(differs_from_oracle(list, ray, map, grid), "");
          entries += list.entries.size();
          ties += list.result.path_counts.tie_checks;
          fallbacks += list.result.path_counts.rounding_fallbacks;
        }
      }
    }
  }
  std::printf("%llu entries, %llu exact tie checks, %llu exact roundings\n",
              static_cast<unsigned long long>(entries), static_cast<unsigned long long>(ties),
              static_cast<unsigned long long>(fallbacks));
  // The rays were drawn to tie and to start on boundaries: both must have happened.
  EXPECT_GT(entries, static_cast<std::uint64_t>(maps * rays_per_map));
  EXPECT_GT(ties, 0u);
}

TEST(WorldTraversal, RandomAnisotropicMapsMatchTheOracleInDouble) {
  check_random_maps<double>(20261216, 40, 12);
}

TEST(WorldTraversal, RandomAnisotropicMapsMatchTheOracleInFloat) {
  check_random_maps<float>(20261217, 40, 12);
}

// The identity map is index space: the world traversal must give the index traversal's list
// (its own exact crossings), every cell and time, from a different computation.
TEST(WorldTraversal, IdentityMapGivesTheIndexSpaceList) {
  const std::uint64_t seed = 77;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const world::AxisMap identity;
  for (int i = 0; i < 300; ++i) {
    Ray<double> ray = testing::random_world_ray<double>(random, identity);
    for (Convention convention : {Convention::cell, Convention::node}) {
      const Grid grid{convention, 0};
      const auto world = world_list(ray, identity, grid);
      const auto index = testing::trace_list(ray, grid);
      ASSERT_EQ(world.result.error, index.result.error) << testing::ray_text(ray);
      ASSERT_EQ(world.entries.size(), index.entries.size()) << testing::ray_text(ray);
      for (std::size_t k = 0; k < index.entries.size(); ++k) {
        ASSERT_EQ(world.entries[k].ijk, index.entries[k].ijk) << testing::ray_text(ray);
        ASSERT_EQ(world.entries[k].t_enter, index.entries[k].t_enter) << testing::ray_text(ray);
        ASSERT_EQ(world.entries[k].t_exit, index.entries[k].t_exit) << testing::ray_text(ray);
      }
    }
  }
}

// s = 0.1, T = 0.3: no world boundary T + s m is a double, and the index-space ray that
// OpenVDB's map gives ((o - T) (1 / s), d (1 / s), rounded) is not the world ray. Among seeded
// double rays, some must get another list from the naive transform (another time or cell),
// while the exact world path matches the oracle on every one of them. (Float rays rarely show
// it: the naive transform's errors, near 2^-53 relative, are mostly below float's rounding.)
template <class T>
void check_naive_transform_differs(std::uint64_t seed) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const world::AxisMap map = axis_map({0.3, 0.3, 0.3}, {0.1, 0.1, 0.1});
  int naive_wrong = 0;
  bool shown = false;
  for (int i = 0; i < 400; ++i) {
    const Ray<T> ray = testing::random_world_ray<T>(random, map);
    const Grid grid{Convention::cell, 0};
    const auto exact = world_list(ray, map, grid);
    ASSERT_EQ(differs_from_oracle(exact, ray, map, grid), "");
    const auto naive = testing::trace_list(naive_index_ray(ray, map), grid);
    if (differs_from_oracle(naive, ray, map, grid) != "") {
      ++naive_wrong;
      if (!shown) {
        std::printf("naive transform wrong: %s\n",
                    differs_from_oracle(naive, ray, map, grid).c_str());
        shown = true;
      }
    }
  }
  std::printf("%d of 400 rays wrong through the naive transform\n", naive_wrong);
  EXPECT_GT(naive_wrong, 0);
}

TEST(WorldTraversal, NaiveTransformToIndexSpaceDiffersWhereTheExactPathDoesNot) {
  check_naive_transform_differs<double>(5);
}

// One such ray by hand: the world plane x = 0.3 + 0.1 * 2.5 (cell 3's lower face, u = 2.5,
// with the doubles 0.3 and 0.1) is no double. The ray starts at the double 0.55, whose exact u
// is 2.5 + 4.16e-16, inside cell 3, and moves down at speed 1: the exact list leaves cell 3 at
// t = 3 * 2^-56 (4.16e-17). The naive index coordinate (0.55 - 0.3) * (1 / 0.1) rounds to
// 2.5 + 2^-51, and the naive list, at speed 10 in index space, leaves cell 3 at the double
// nearest 2^-51 / 10 (4.44e-17): wrong in its first digit.
TEST(WorldTraversal, StartNearANonRepresentableBoundary) {
  const world::AxisMap map = axis_map({0.3, 0.3, 0.3}, {0.1, 0.1, 0.1});
  const Ray<double> ray{{0.55, 0.31, 0.32}, {-1, 0, 0}, 0, 0.25};
  const Grid grid{Convention::cell, 0};
  const auto exact = world_list(ray, map, grid);
  ASSERT_EQ(differs_from_oracle(exact, ray, map, grid), "");
  const auto naive = testing::trace_list(naive_index_ray(ray, map), grid);
  EXPECT_NE(differs_from_oracle(naive, ray, map, grid), "");
  ASSERT_FALSE(exact.entries.empty());
  ASSERT_FALSE(naive.entries.empty());
  EXPECT_EQ(exact.entries[0].ijk, (Index3{3, 0, 0}));
  EXPECT_EQ(exact.entries[0].t_exit, 3 * 0x1p-56);
  EXPECT_EQ(naive.entries[0].ijk, (Index3{3, 0, 0}));
  EXPECT_EQ(naive.entries[0].t_exit, 0x1p-51 / 10);
}

// Origins within a few ulps of a world boundary W(m) = T + s m on one axis, the boundary a
// random half-integer or integer m: the numerator N = (T - o) + s m of that crossing cancels to
// a few ulps of o, and its crossing time is tiny. Seeded random maps, directions toward and away
// from the boundary, both precisions and conventions, against the oracle. (Here T - o is exact;
// world_numerator_cancellation_test.cpp makes it inexact, with the high parts cancelling.)
template <class T>
void check_origins_beside_boundaries(std::uint64_t seed, int rays) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> axis_of(0, 2), steps(-3, 3), boundary(-40, 40);
  std::uniform_real_distribution<double> speed(-8, 8);
  std::uint64_t entries = 0;
  for (int i = 0; i < rays; ++i) {
    const world::AxisMap map = testing::random_map(random);
    Ray<T> ray = testing::random_world_ray<T>(random, map);
    const int a = axis_of(random);
    const double m = 0.5 * boundary(random);
    T o = static_cast<T>(map.translation()[a] + map.scale()[a] * m);
    for (int k = steps(random); k != 0; k += k > 0 ? -1 : 1)
      o = std::nextafter(o, k > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity());
    ray.origin[a] = o;
    ray.direction[a] = static_cast<T>(map.scale()[a] * speed(random));
    ray.t0 = 0;
    ray.t1 = 1;
    for (Convention convention : {Convention::cell, Convention::node}) {
      const Grid grid{convention, 0};
      const auto list = world_list(ray, map, grid);
      ASSERT_EQ(differs_from_oracle(list, ray, map, grid), "");
      entries += list.entries.size();
    }
  }
  EXPECT_GT(entries, static_cast<std::uint64_t>(rays));
}

TEST(WorldTraversal, OriginsBesideWorldBoundariesInDouble) {
  check_origins_beside_boundaries<double>(20261218, 400);
}

TEST(WorldTraversal, OriginsBesideWorldBoundariesInFloat) {
  check_origins_beside_boundaries<float>(20261219, 400);
}

// Ties: from the origin T along s (1, 1, 1), s (1, 2, -1), ... every boundary at integer u is
// met at the integer or half-integer time, by several axes at once.
TEST(WorldTraversal, TiesInWorldSpace) {
  std::uint64_t ties = 0;
  for (const auto& [translation, scale] :
       std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>>{
           {{0.3, 0.3, 0.3}, {0.1, 0.1, 0.1}},
           {{0.3, -0.7, 12.34}, {0.1, 1.0 / 3, 2.5}},
           {{-5, 0, 1e-3}, {-0.3, 777.7, -0.1}}}) {
    const world::AxisMap map = axis_map(translation, scale);
    for (const std::array<double, 3>& v :
         {std::array<double, 3>{1, 1, 1}, {1, 2, -1}, {-2, 0, 2}, {1, -1, 0}}) {
      Ray<double> ray;
      for (int a = 0; a < 3; ++a) {
        ray.origin[a] = translation[a];
        ray.direction[a] = scale[a] * v[a];
      }
      ray.t0 = -2;
      ray.t1 = 3;
      for (Convention convention : {Convention::cell, Convention::node}) {
        const Grid grid{convention, 0};
        const auto list = world_list(ray, map, grid);
        ASSERT_EQ(differs_from_oracle(list, ray, map, grid), "");
        ties += list.result.path_counts.tie_checks;
        Ray<float> ray_f;
        for (int a = 0; a < 3; ++a) {
          ray_f.origin[a] = static_cast<float>(ray.origin[a]);
          ray_f.direction[a] = static_cast<float>(ray.direction[a]);
        }
        ray_f.t0 = -2;
        ray_f.t1 = 3;
        ASSERT_EQ(differs_from_oracle(world_list(ray_f, map, grid), ray_f, map, grid), "");
      }
    }
  }
  EXPECT_GT(ties, 0u);
}

// Far origins and huge times: the index origin near 10^8 (world near 10^7), the ray slow
// enough that t reaches 10^13 over a few dozen cells; and one near the int32 end.
TEST(WorldTraversal, HugeTimesAndFarOrigins) {
  const world::AxisMap map = axis_map({0.3, -1e3, 7}, {0.1, 0.37, -2.5});
  for (const double u : {1e8, -2.0e9, 2147483000.0}) {
    Ray<double> ray;
    for (int a = 0; a < 3; ++a) {
      ray.origin[a] = map.translation()[a] + map.scale()[a] * (u + a * 0.3);
      ray.direction[a] = map.scale()[a] * (a + 1) * 1e-12;
    }
    ray.t0 = 1e12;
    ray.t1 = 1.5e13;
    for (Convention convention : {Convention::cell, Convention::node}) {
      const Grid grid{convention, 0};
      const auto list = world_list(ray, map, grid);
      ASSERT_EQ(differs_from_oracle(list, ray, map, grid), "");
      EXPECT_GT(list.entries.size(), 10u);
      Ray<float> ray_f;
      for (int a = 0; a < 3; ++a) {
        ray_f.origin[a] = static_cast<float>(ray.origin[a]);
        ray_f.direction[a] = static_cast<float>(ray.direction[a]);
      }
      ray_f.t0 = 1e12f;
      ray_f.t1 = 1.5e13f;
      ASSERT_EQ(differs_from_oracle(world_list(ray_f, map, grid), ray_f, map, grid), "");
    }
  }
}

TEST(WorldTraversal, RejectsAsTheOracleDoes) {
  const world::AxisMap map = axis_map({0.3, 0, 0}, {0.1, 1e-3, 2});
  const Grid grid{Convention::cell, 0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Ray<double>& ray : {Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, nan},
                                 Ray<double>{{0, 0, 0}, {0, 0, 0}, 0, 1},
                                 Ray<double>{{0, 0, 0}, {1, 0, 0}, 1, 0},
                                 // u = x / 1e-3 passes 2^31 at x = 2147483.6475
                                 Ray<double>{{0, 2147483.0, 0}, {0, 1, 0}, 0, 1},
                                 Ray<double>{{0, 2147483.0, 0}, {0, 1, 0}, 0, 0.5},
                                 // the same range from its far end: the start is beyond 2^31
                                 Ray<double>{{0, 2147484.0, 0}, {0, -1, 0}, 0, 1},
                                 // and mirrored: the start is below -2^31
                                 Ray<double>{{0, -2147484.0, 0}, {0, 1, 0}, 0, 1}}) {
    const auto list = world_list(ray, map, grid);
    EXPECT_EQ(differs_from_oracle(list, ray, map, grid), "");
  }
  EXPECT_EQ(world_list(Ray<double>{{0, 2147483.0, 0}, {0, 1, 0}, 0, 1}, map, grid).result.error,
            RayError::index_out_of_range);
  EXPECT_EQ(world_list(Ray<double>{{0, 2147484.0, 0}, {0, -1, 0}, 0, 1}, map, grid).result.error,
            RayError::index_out_of_range);
  EXPECT_EQ(world_list(Ray<double>{{0, -2147484.0, 0}, {0, 1, 0}, 0, 1}, map, grid).result.error,
            RayError::index_out_of_range);
  EXPECT_EQ(world_list(Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, 1}, map, Grid{Convention::cell, 32})
                .result.error,
            RayError::level_out_of_range);
}

// The cap: a list longer than max_entries stops after that many, marked truncated, with the
// same entries as the uncapped list, as the oracle's capped list.
TEST(WorldTraversal, CapTruncatesAsTheOracleDoes) {
  const world::AxisMap map = axis_map({0.3, 0, 0}, {0.1, 1e-3, 2});
  const Grid grid{Convention::cell, 0};
  const Ray<double> ray{{0, 0, 0}, {1, 0.01, 0.5}, 0, 3};
  const auto whole = world_list(ray, map, grid);
  ASSERT_FALSE(whole.result.truncated);
  ASSERT_GT(whole.entries.size(), 5u);
  const auto capped = world_list(ray, map, grid, 5);
  EXPECT_TRUE(capped.result.truncated);
  EXPECT_EQ(capped.result.entries, 5u);
  ASSERT_EQ(capped.entries.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(capped.entries[k].ijk, whole.entries[k].ijk) << k;
    EXPECT_EQ(capped.entries[k].t_enter, whole.entries[k].t_enter) << k;
    EXPECT_EQ(capped.entries[k].t_exit, whole.entries[k].t_exit) << k;
  }
  EXPECT_EQ(differs_from_oracle(capped, ray, map, grid, 5), "");
}

// Every map refusal has its own name for messages, and a value outside the enumeration is
// "unknown".
TEST(WorldMap, EveryRefusalHasItsOwnName) {
  const world::MapError errors[] = {world::MapError::none,
                                    world::MapError::non_finite,
                                    world::MapError::zero_scale,
                                    world::MapError::scale_out_of_range,
                                    world::MapError::translation_out_of_range,
                                    world::MapError::not_axis_aligned,
                                    world::MapError::not_linear};
  std::set<std::string> names;
  for (world::MapError error : errors) names.insert(world::describe(error));
  EXPECT_EQ(names.size(), std::size(errors));
  EXPECT_EQ(names.count("unknown"), 0u);
  EXPECT_STREQ(world::describe(world::MapError::zero_scale), "zero scale");
  EXPECT_STREQ(world::describe(static_cast<world::MapError>(200)), "unknown");
}

TEST(WorldMap, RejectsMapsOutsideTheValidatedRange) {
  world::AxisMap map;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(world::AxisMap::make({0, 0, 0}, {1, inf, 1}, map), world::MapError::non_finite);
  EXPECT_EQ(world::AxisMap::make({0, 0, inf}, {1, 1, 1}, map), world::MapError::non_finite);
  EXPECT_EQ(world::AxisMap::make({0, 0, 0}, {1, 0, 1}, map), world::MapError::zero_scale);
  EXPECT_EQ(world::AxisMap::make({0, 0, 0}, {1, 0x1p-401, 1}, map),
            world::MapError::scale_out_of_range);
  EXPECT_EQ(world::AxisMap::make({0, 0, 0}, {0x1p401, 1, 1}, map),
            world::MapError::scale_out_of_range);
  EXPECT_EQ(world::AxisMap::make({0, -0x1p401, 0}, {1, 1, 1}, map),
            world::MapError::translation_out_of_range);
  EXPECT_EQ(world::AxisMap::make({0, 0, 0}, {1, 0x1p-400, -0x1p400}, map), world::MapError::none);
  EXPECT_EQ(map.scale()[2], -0x1p400);
  // A rejected map leaves the map as it was.
  EXPECT_EQ(world::AxisMap::make({1, 1, 1}, {0, 1, 1}, map), world::MapError::zero_scale);
  EXPECT_EQ(map.translation()[0], 0);
}

}  // namespace
}  // namespace celldda
