// Exact invariances of the contract, held by exact mode on seeded random rays in both
// conventions, both precisions and levels 0, 3, 7 (the CGAL test style):
//  - permuting the axes permutes every index and changes no time;
//  - translating the origin by a multiple of the block edge shifts every index by it;
//  - reversing the ray (o, -d, [-t1, -t0]) visits the same points: the list reversed, times
//    negated (rounding to nearest is symmetric);
//  - doubling d and halving t visits the same points: times halved exactly.
// Reflecting an axis is not an invariance: cells are half-open on one side.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "support/random_rays.hpp"
#include "support/trace_list.hpp"

namespace celldda {
namespace {

constexpr std::uint64_t seed = 424242;
constexpr int rays_per_grid = 400;

template <class T>
std::vector<Entry<T>> exact_list(const Ray<T>& ray, Grid grid) {
  auto traced = testing::trace_list(ray, grid);
  EXPECT_EQ(traced.result.error, RayError::none) << testing::ray_text(ray);
  return traced.entries;
}

// Runs `check(ray, grid)` until it reports a failure (returns false).
template <class T, class Check>
void for_random_rays(Check check) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  testing::RandomRays rays(seed);
  for (Convention convention : {Convention::cell, Convention::node})
    for (unsigned level : {0u, 3u, 7u})
      for (int i = 0; i < rays_per_grid; ++i)
        if (!check(rays.next<T>(), Grid{convention, level})) return;
}

// Compares two lists; on a difference reports the ray and returns false.
template <class T>
bool same_lists(const std::vector<Entry<T>>& got, const std::vector<Entry<T>>& expected,
                const Ray<T>& ray, Grid grid) {
  const std::string got_text = testing::to_text(got), expected_text = testing::to_text(expected);
  EXPECT_EQ(got_text, expected_text) << "ray " << testing::ray_text(ray) << " level " << grid.level
                                     << (grid.convention == Convention::cell ? " cell" : " node");
  return got_text == expected_text;
}

template <class T>
class Invariance : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Invariance, Precisions);

TYPED_TEST(Invariance, AxisPermutation) {
  using T = TypeParam;
  for_random_rays<T>([](const Ray<T>& ray, Grid grid) {
    const int cycle[3] = {1, 2, 0};  // new axis a is old axis cycle[a]
    Ray<T> permuted = ray;
    for (int a = 0; a < 3; ++a) {
      permuted.origin[a] = ray.origin[cycle[a]];
      permuted.direction[a] = ray.direction[cycle[a]];
    }
    std::vector<Entry<T>> expected = exact_list(ray, grid);
    for (Entry<T>& e : expected) e.ijk = {e.ijk[cycle[0]], e.ijk[cycle[1]], e.ijk[cycle[2]]};
    return same_lists(exact_list(permuted, grid), expected, ray, grid);
  });
}

TYPED_TEST(Invariance, TranslationByBlockMultiples) {
  using T = TypeParam;
  int translated = 0;
  for_random_rays<T>([&](const Ray<T>& ray, Grid grid) {
    const std::int32_t edge = 1 << grid.level;
    const std::int32_t shift[3] = {3 * edge, -2 * edge, edge};
    Ray<T> moved = ray;
    for (int a = 0; a < 3; ++a) {
      moved.origin[a] = ray.origin[a] + static_cast<T>(shift[a]);
      // The invariance holds for the exact translation only; in float it can round.
      if (moved.origin[a] - static_cast<T>(shift[a]) != ray.origin[a]) return true;
    }
    ++translated;
    std::vector<Entry<T>> expected = exact_list(ray, grid);
    for (Entry<T>& e : expected)
      for (int a = 0; a < 3; ++a) e.ijk[a] += shift[a];
    return same_lists(exact_list(moved, grid), expected, ray, grid);
  });
  EXPECT_GE(translated, 6 * rays_per_grid / 2);  // most random rays translate exactly
}

TYPED_TEST(Invariance, Reversal) {
  using T = TypeParam;
  for_random_rays<T>([](const Ray<T>& ray, Grid grid) {
    Ray<T> reversed = ray;
    for (int a = 0; a < 3; ++a) reversed.direction[a] = -ray.direction[a];
    reversed.t0 = -ray.t1;
    reversed.t1 = -ray.t0;
    std::vector<Entry<T>> expected = exact_list(ray, grid);
    std::reverse(expected.begin(), expected.end());
    for (Entry<T>& e : expected) e = {e.ijk, -e.t_exit, -e.t_enter};
    return same_lists(exact_list(reversed, grid), expected, ray, grid);
  });
}

TYPED_TEST(Invariance, PowerOfTwoTimeScaling) {
  using T = TypeParam;
  for_random_rays<T>([](const Ray<T>& ray, Grid grid) {
    Ray<T> faster = ray;
    for (int a = 0; a < 3; ++a) faster.direction[a] = 2 * ray.direction[a];
    faster.t0 = ray.t0 / 2;
    faster.t1 = ray.t1 / 2;
    std::vector<Entry<T>> expected = exact_list(ray, grid);
    for (Entry<T>& e : expected) e = {e.ijk, e.t_enter / 2, e.t_exit / 2};
    return same_lists(exact_list(faster, grid), expected, ray, grid);
  });
}

}  // namespace
}  // namespace celldda
