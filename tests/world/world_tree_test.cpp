// The tree queries for world rays (celldda/world/world_tree.hpp) keep the tree walk's
// invariant in world space: on seeded random trees held in sets and random anisotropic maps,
// the active voxels, the first active voxel and the spans are, bit for bit, the flat exact
// world traversal (checked against the oracle in world_traversal_test.cpp) filtered by the
// sets; with the identity map they are the index-space queries' answers.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "celldda/tree/tree_queries.hpp"
#include "celldda/world/world_tree.hpp"
#include "support/random_tree.hpp"
#include "support/set_tree.hpp"
#include "support/trace_list.hpp"
#include "world/world_support.hpp"

namespace celldda {
namespace {

using tree::ActiveEntry;
using tree::Span;
using tree::Tiles;

testing::SetTree<3> build(const testing::TreeRecipe& recipe) {
  testing::SetTree<3> tree({4, 2, 1});
  for (const Index3& v : recipe.voxels) tree.add_voxel(v);
  for (const auto& [k, v] : recipe.tiles) tree.add_tile(k, v);
  return tree;
}

template <class T>
std::vector<Entry<T>> active_of(const testing::SetTree<3>& tree, const std::vector<Entry<T>>& flat) {
  std::vector<Entry<T>> list;
  for (const Entry<T>& e : flat)
    if (tree.is_active(e.ijk)) list.push_back(e);
  return list;
}

// Spans from the filtered flat list: consecutive flat entries that are both active join.
template <class T>
std::vector<Span<T>> spans_of(const testing::SetTree<3>& tree, const std::vector<Entry<T>>& flat) {
  std::vector<Span<T>> list;
  bool open = false;
  for (const Entry<T>& e : flat) {
    if (!tree.is_active(e.ijk)) {
      open = false;
      continue;
    }
    if (open) list.back().t_exit = e.t_exit;
    else list.push_back({e.t_enter, e.t_exit});
    open = true;
  }
  return list;
}

// Whether the world queries of `ray` are the flat world list filtered; false when the flat
// traversal rejects the ray (an end beyond int32), which the tree does not need.
template <class T>
bool check(const testing::SetTree<3>& tree, const world::AxisMap& map, const Ray<T>& ray,
           Convention convention, std::uint64_t& active_met) {
  const auto flat = testing::world_list(ray, map, Grid{convention, 0}, 1u << 20);
  if (flat.result.error != RayError::none) return false;
  const std::string what = testing::ray_text(ray);
  std::vector<ActiveEntry<T>> got;
  const auto result = tree::for_each_active(tree, map, ray, convention, Tiles::expanded,
                                            [&](const ActiveEntry<T>& e) {
                                              got.push_back(e);
                                              return true;
                                            });
  EXPECT_EQ(result.error, RayError::none) << what;
  const std::vector<Entry<T>> expected = active_of(tree, flat.entries);
  EXPECT_EQ(got.size(), expected.size()) << what;
  for (std::size_t i = 0; i < std::min(got.size(), expected.size()); ++i) {
    EXPECT_EQ(got[i].ijk, expected[i].ijk) << what << " entry " << i;
    EXPECT_EQ(got[i].t_enter, expected[i].t_enter) << what << " entry " << i;
    EXPECT_EQ(got[i].t_exit, expected[i].t_exit) << what << " entry " << i;
  }
  const std::optional<ActiveEntry<T>> first = tree::first_active(tree, map, ray, convention);
  EXPECT_EQ(first.has_value(), !expected.empty()) << what;
  if (first && !expected.empty()) {
    EXPECT_EQ(first->ijk, expected[0].ijk) << what;
    EXPECT_EQ(first->t_enter, expected[0].t_enter) << what;
  }
  std::vector<Span<T>> spans;
  tree::for_each_span(tree, map, ray, convention, [&](const Span<T>& s) {
    spans.push_back(s);
    return true;
  });
  const std::vector<Span<T>> expected_spans = spans_of(tree, flat.entries);
  EXPECT_EQ(spans.size(), expected_spans.size()) << what;
  for (std::size_t i = 0; i < std::min(spans.size(), expected_spans.size()); ++i) {
    EXPECT_EQ(spans[i].t_enter, expected_spans[i].t_enter) << what << " span " << i;
    EXPECT_EQ(spans[i].t_exit, expected_spans[i].t_exit) << what << " span " << i;
  }
  active_met += got.size();
  return true;
}

TEST(WorldTree, QueriesAreTheFlatWorldTraversalFiltered) {
  const std::uint64_t seed = 424242;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uint64_t active_met = 0;
  int checked = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto recipe = testing::random_tree<3>(random, 3, 150, 3, 3, {12, 6, 3}, [&](auto& r) {
      std::uniform_int_distribution<int> offset(-32, 32);
      Index3 c{};
      for (int a = 0; a < 3; ++a) c[a] = offset(r);
      return c;
    });
    const testing::SetTree<3> tree = build(recipe);
    for (int i = 0; i < 30; ++i) {
      const world::AxisMap map = testing::random_map(random);
      for (Convention convention : {Convention::cell, Convention::node}) {
        checked += check(tree, map, testing::to_world(testing::aimed_ray<double>(random, recipe, 3), map),
                         convention, active_met);
        checked += check(tree, map, testing::to_world(testing::aimed_ray<float>(random, recipe, 3), map),
                         convention, active_met);
        // From T along s times small integers: ties in world space inside the tree.
        Ray<double> tie = testing::random_world_ray<double>(random, map);
        checked += check(tree, map, tie, convention, active_met);
        if (HasFailure()) return;
      }
    }
  }
  std::printf("%d rays checked, %llu active voxels met\n", checked,
              static_cast<unsigned long long>(active_met));
  EXPECT_GT(checked, 800);
  EXPECT_GT(active_met, static_cast<std::uint64_t>(checked));
}

// A ray that does not move on y and lies on the world plane of a face of the tree's bounds, a
// tile filling voxels 0 .. 15: on the lower face it is inside the half-open box, on the upper
// face outside it, where it meets no block at all. The maps' components are binary fractions,
// so each face's world coordinate is a double and the origin lies on it exactly; the second
// map mirrors x and z.
TEST(WorldTree, NonMovingAxisOnAFaceOfTheBounds) {
  testing::SetTree<3> tree({4, 2, 1});
  ASSERT_TRUE(tree.add_tile(0, {0, 0, 0}));
  const world::AxisMap maps[] = {testing::axis_map({1.5, 1.5, 1.5}, {0.25, 0.25, 0.25}),
                                 testing::axis_map({3, -2, 0.5}, {-0.5, 0.5, -0.125})};
  for (const world::AxisMap& map : maps) {
    for (Convention convention : {Convention::cell, Convention::node}) {
      const double h = convention == Convention::cell ? 0.5 : 0;
      const auto world = [&](int a, double u) { return map.translation()[a] + map.scale()[a] * u; };
      for (const bool upper : {false, true}) {
        const double face = upper ? 16 - h : -h;
        const Ray<double> ray{{world(0, -1 - h), world(1, face), world(2, 8)},
                              {map.scale()[0], 0, 0}, 0, 20};
        int visits = 0;
        tree::for_each_node(tree, map, ray, convention, [&](const tree::NodeVisit<double>&) {
          ++visits;
          return true;
        });
        const auto first = tree::first_active(tree, map, ray, convention);
        if (!upper) {
          EXPECT_GT(visits, 0) << testing::ray_text(ray);
          ASSERT_TRUE(first.has_value()) << testing::ray_text(ray);
          EXPECT_EQ(first->ijk, (Index3{0, 0, 8})) << testing::ray_text(ray);
        } else {
          EXPECT_EQ(visits, 0) << testing::ray_text(ray);
          EXPECT_FALSE(first.has_value()) << testing::ray_text(ray);
        }
      }
    }
  }
}

TEST(WorldTree, IdentityMapGivesTheIndexSpaceAnswers) {
  const std::uint64_t seed = 99;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const auto recipe = testing::random_tree<3>(random, 3, 150, 3, 3, {12, 6, 3}, [&](auto& r) {
    std::uniform_int_distribution<int> offset(-32, 32);
    return Index3{offset(r), offset(r), offset(r)};
  });
  const testing::SetTree<3> tree = build(recipe);
  const world::AxisMap identity;
  for (int i = 0; i < 200; ++i) {
    const Ray<double> ray = testing::aimed_ray<double>(random, recipe, 3);
    for (Convention convention : {Convention::cell, Convention::node}) {
      std::vector<ActiveEntry<double>> world, index;
      const auto collect = [](std::vector<ActiveEntry<double>>& into) {
        return [&into](const ActiveEntry<double>& e) {
          into.push_back(e);
          return true;
        };
      };
      tree::for_each_active(tree, identity, ray, convention, Tiles::whole, collect(world));
      tree::for_each_active(tree, ray, convention, Tiles::whole, collect(index));
      ASSERT_EQ(world.size(), index.size()) << testing::ray_text(ray);
      for (std::size_t k = 0; k < index.size(); ++k) {
        ASSERT_EQ(world[k].ijk, index[k].ijk) << testing::ray_text(ray);
        ASSERT_EQ(world[k].level, index[k].level) << testing::ray_text(ray);
        ASSERT_EQ(world[k].t_enter, index[k].t_enter) << testing::ray_text(ray);
        ASSERT_EQ(world[k].t_exit, index[k].t_exit) << testing::ray_text(ray);
      }
    }
  }
}

// world::compare, the order of world instants: values as values, an infinite value on either
// side, and crossings whose rounded times are equal, decided exactly.
TEST(WorldTree, InstantsCompareExactlyWhenTheirRoundedTimesTie) {
  exact::PathCounts counts;
  const double inf = std::numeric_limits<double>::infinity();
  // x = u / 2 on axes 0 and 1: u0 = 1/2 + t and u1 = 1/2 - t, so u0 = 1 and u1 = 0 at t = 1/2.
  const world::AxisMap half = testing::axis_map({0, 0, 0}, {0.5, 0.5, 1});
  const Ray<double> tie{{0.25, 0.25, 0.25}, {0.5, -0.5, 0}, 0, 1};
  const auto line = world::WorldLine::of(tie, Convention::node, half);
  const tree::Instant u0_reaches_1{0, 1.0}, u1_reaches_0{1, 0.0};
  EXPECT_EQ(world::compare(line, u0_reaches_1, u1_reaches_0, counts), 0);
  EXPECT_EQ(world::compare(line, u1_reaches_0, tree::Instant{-1, 0.5}, counts), 0);
  EXPECT_EQ(world::compare(line, tree::Instant{-1, 0.5}, tree::Instant{-1, 0.5}, counts), 0);
  EXPECT_EQ(world::compare(line, tree::Instant{-1, 0.25}, tree::Instant{-1, 0.5}, counts), -1);
  EXPECT_EQ(world::compare(line, tree::Instant{-1, 0.5}, tree::Instant{-1, 0.25}, counts), 1);
  EXPECT_EQ(world::compare(line, tree::Instant{-1, inf}, u0_reaches_1, counts), 1);
  EXPECT_EQ(world::compare(line, tree::Instant{-1, -inf}, u0_reaches_1, counts), -1);
  EXPECT_EQ(world::compare(line, u0_reaches_1, tree::Instant{-1, inf}, counts), -1);
  EXPECT_EQ(world::compare(line, u0_reaches_1, tree::Instant{-1, -inf}, counts), 1);
  // Identity map, o = (0, 2^-60, 0), d = (1, 1, 1): u0 = 1 at t = 1, u1 = 1 at t = 1 - 2^-60,
  // both rounded to 1.
  const Ray<double> near{{0, 0x1p-60, 0}, {1, 1, 1}, 0, 4};
  const auto near_line = world::WorldLine::of(near, Convention::node, world::AxisMap{});
  const tree::Instant x{0, 1.0}, y{1, 1.0};
  EXPECT_EQ(world::compare(near_line, x, y, counts), 1);
  EXPECT_EQ(world::compare(near_line, y, x, counts), -1);
  EXPECT_EQ(world::compare(near_line, y, tree::Instant{-1, 1.0}, counts), -1);
  EXPECT_EQ(world::compare(near_line, tree::Instant{-1, 1.0}, y, counts), 1);
  EXPECT_GT(counts.tie_checks, 0u);
}

// Semi-infinite world rays, beside the bounds too, and a rejected one: the tree's own rules.
TEST(WorldTree, SemiInfiniteAndRejectedRays) {
  testing::SetTree<3> tree({4, 2, 1});
  tree.add_voxel({3, 4, 5});
  const world::AxisMap map = testing::axis_map({0.3, 0.3, 0.3}, {0.1, -0.2, 0.1});
  const double inf = std::numeric_limits<double>::infinity();
  // Along x through voxel (3, 4, 5): u_y = (x_y - 0.3) / -0.2 = 4 at x_y = -0.5.
  const Ray<double> ray{{-10, -0.5, 0.8}, {1, 0, 0}, -inf, inf};
  const auto first = tree::first_active(tree, map, ray, Convention::cell);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->ijk, (Index3{3, 4, 5}));
  // Cell 3 starts at u = 2.5: x = 0.3 + 0.25 (exactly, in real arithmetic), t = x + 10.
  const auto exact = oracle::round_to_double(CGAL::Exact_rational(0.3) +
                                             CGAL::Exact_rational(0.1) * CGAL::Exact_rational(5, 2) +
                                             CGAL::Exact_rational(10));
  EXPECT_EQ(first->t_enter, exact);
  // The same line beside the tree's bounds ([-1/2, 31/2) in u_y): u_y = 20 at x_y = -3.7, and
  // u_y = -3 at x_y = 0.9 (the negative scale mirrors y). Either way nothing, and no error.
  for (double beside : {-3.7, 0.9}) {
    RayError none = RayError::zero_direction;
    EXPECT_FALSE(tree::first_active(tree, map, Ray<double>{{-10, beside, 0.8}, {1, 0, 0}, -inf, inf},
                                    Convention::cell, &none)
                     .has_value())
        << beside;
    EXPECT_EQ(none, RayError::none) << beside;
  }
  RayError error = RayError::none;
  EXPECT_FALSE(tree::first_active(tree, map, Ray<double>{{0, 0, 0}, {0, 0, 0}, 0, 1},
                                  Convention::cell, &error));
  EXPECT_EQ(error, RayError::zero_direction);
}

}  // namespace
}  // namespace celldda
