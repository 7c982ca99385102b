// World space through the adapters (contract section 10): a FloatGrid with an anisotropic
// ScaleTranslateMap answers world rays exactly (against the oracle's own world traversal, which
// maps the world line to index space in exact rationals itself, filtered by OpenVDB's
// isValueOn); every axis-aligned OpenVDB map type
// gives its exact AxisMap; a rotated (affine) grid gives index_ray(), OpenVDB's own
// worldToIndex, and the index-space answers of that ray; a frustum grid is refused. The NanoVDB
// copy (openToNanoVDB) has the same map and the same world answers, bit for bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nanovdb/util/OpenToNanoVDB.h>
#include <openvdb/math/Maps.h>
#include <openvdb/openvdb.h>

#include "celldda/tree/tree_queries.hpp"
#include "celldda/world/world_tree.hpp"
#include "celldda_nanovdb/tree_view.hpp"
#include "celldda_nanovdb/world.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "celldda_openvdb/world.hpp"
#include "celldda_oracle_trees/tree_reference.hpp"
#include "support/openvdb_tree_from_recipe.hpp"
#include "support/random_tree.hpp"
#include "support/trace_list.hpp"
#include "world/world_support.hpp"

namespace celldda {
namespace {

using oracle::trees::rounded;
using oracle::trees::TreeReference;
using tree::ActiveEntry;
using tree::Span;
using tree::Tiles;
namespace math = ::openvdb::math;

openvdb::FloatGrid::Ptr random_grid(std::mt19937_64& random, testing::TreeRecipe& recipe) {
  recipe = testing::random_tree<3>(random, 3, 150, 3, 2, {4096, 128, 8}, [](auto& r) {
    std::uniform_int_distribution<int> offset(-150, 150);
    return Index3{offset(r), offset(r), offset(r)};
  });
  return openvdb::FloatGrid::create(
      std::make_shared<openvdb::FloatTree>(testing::openvdb_tree_from<openvdb::FloatTree>(recipe)));
}

template <class T, class View>
std::vector<ActiveEntry<T>> world_active(const View& view, const world::AxisMap& map,
                                         const Ray<T>& ray, Convention convention) {
  std::vector<ActiveEntry<T>> list;
  const auto result = tree::for_each_active(view, map, ray, convention, Tiles::expanded,
                                            [&](const ActiveEntry<T>& e) {
                                              list.push_back(e);
                                              return true;
                                            });
  EXPECT_EQ(result.error, RayError::none);
  return list;
}

// The world queries of one ray against the brute force: the oracle's own world traversal of
// the whole ray (exact rationals, oracle::trace_world) filtered by OpenVDB's isValueOn; spans
// derived from that list by the tree reference's rule.
template <class T>
void check_world_ray(const openvdb::FloatGrid& grid, const world::AxisMap& map, const Ray<T>& ray,
                     Convention convention, std::uint64_t& active_met) {
  const std::string what = (convention == Convention::cell ? "cell " : "node ") + testing::ray_text(ray);
  const vdb::TreeView<openvdb::FloatTree> view(grid.tree());
  const oracle::WorldMap omap{map.translation(), map.scale()};
  const oracle::Answer flat = oracle::trace_world(testing::numbers(ray), omap, Grid{convention, 0}, 1u << 20);
  ASSERT_EQ(flat.error, RayError::none) << what;
  ASSERT_FALSE(flat.truncated) << what;
  std::vector<oracle::ExactEntry> want;
  for (const oracle::ExactEntry& e : flat.entries)
    if (grid.tree().isValueOn(openvdb::Coord(e.ijk[0], e.ijk[1], e.ijk[2]))) want.push_back(e);
  const auto got = world_active(view, map, ray, convention);
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i)
    ASSERT_TRUE(got[i].ijk == want[i].ijk && got[i].t_enter == rounded<T>(want[i].t_enter) &&
                got[i].t_exit == rounded<T>(want[i].t_exit))
        << what << " entry " << i << ": got " << got[i].ijk[0] << " " << got[i].ijk[1] << " "
        << got[i].ijk[2] << " " << got[i].t_enter << " " << got[i].t_exit << ", want "
        << want[i].ijk[0] << " " << want[i].ijk[1] << " " << want[i].ijk[2] << " "
        << rounded<T>(want[i].t_enter) << " " << rounded<T>(want[i].t_exit);
  active_met += got.size();
  const auto first = tree::first_active(view, map, ray, convention);
  ASSERT_EQ(first.has_value(), !want.empty()) << what;
  if (first) {
    EXPECT_EQ(first->t_enter, rounded<T>(want.front().t_enter)) << what;
  }
  const TreeReference<openvdb::FloatTree> reference(
      grid.tree(), {ray.origin[0], ray.origin[1], ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2]},
      ray.t0, ray.t1, convention, omap);
  const auto want_spans = reference.spans(want);
  std::vector<Span<T>> spans;
  tree::for_each_span(view, map, ray, convention, [&](const Span<T>& s) {
    spans.push_back(s);
    return true;
  });
  ASSERT_EQ(spans.size(), want_spans.size()) << what;
  for (std::size_t i = 0; i < spans.size(); ++i)
    ASSERT_TRUE(spans[i].t_enter == rounded<T>(want_spans[i].t_enter) &&
                spans[i].t_exit == rounded<T>(want_spans[i].t_exit))
        << what << " span " << i;
}

TEST(OpenVdbWorld, ScaleTranslateMapGridAgainstTheBruteForce) {
  const std::uint64_t seed = 31337;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uint64_t active_met = 0;
  int rays = 0;
  for (int trial = 0; trial < 3; ++trial) {
    testing::TreeRecipe recipe;
    openvdb::FloatGrid::Ptr grid = random_grid(random, recipe);
    const math::Vec3d scale(0.1, 0.37, 2.5), translation(0.3, -12.34, 1e-3 * (trial + 1));
    grid->setTransform(std::make_shared<math::Transform>(
        std::make_shared<math::ScaleTranslateMap>(scale, translation)));
    const vdb::World world = vdb::world_of(*grid);
    ASSERT_EQ(world.error, world::MapError::none);
    for (int i = 0; i < 40; ++i)
      for (Convention convention : {Convention::cell, Convention::node}) {
        check_world_ray(*grid, world.map, testing::to_world(testing::aimed_ray<double>(random, recipe, 3), world.map),
                        convention, active_met);
        check_world_ray(*grid, world.map, testing::to_world(testing::aimed_ray<float>(random, recipe, 3), world.map),
                        convention, active_met);
        rays += 2;
        if (HasFailure()) return;
      }
  }
  std::printf("%d world rays, %llu active voxels met\n", rays, static_cast<unsigned long long>(active_met));
  EXPECT_GT(active_met, static_cast<std::uint64_t>(rays));
}

TEST(OpenVdbWorld, EveryAxisAlignedMapTypeGivesItsExactMap) {
  struct Case {
    math::MapBase::Ptr map;
  };
  const math::Vec3d s(0.1, 0.25, 3), t(0.3, -1, 7);
  math::Mat4d diagonal = math::Mat4d::identity();
  for (int a = 0; a < 3; ++a) {
    diagonal(a, a) = s[a];
    diagonal(3, a) = t[a];
  }
  const std::vector<Case> cases{
      {std::make_shared<math::ScaleMap>(s)},
      {std::make_shared<math::UniformScaleMap>(0.1)},
      {std::make_shared<math::ScaleTranslateMap>(s, t)},
      {std::make_shared<math::UniformScaleTranslateMap>(0.1, t)},
      {std::make_shared<math::TranslationMap>(t)},
      {std::make_shared<math::AffineMap>(diagonal)},
  };
  for (const Case& c : cases) {
    // Transform's constructor may simplify the map (through its affine matrix, which rounds a
    // translated scale): the map a grid holds is the transform's, read here from its own
    // affine matrix, x' = x m[0][0] + m[3][0] per axis.
    const math::Transform transform(c.map);
    const math::Mat4d m = transform.baseMap()->getAffineMap()->getMat4();
    const vdb::World world = vdb::world_of(transform);
    ASSERT_EQ(world.error, world::MapError::none) << c.map->type();
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(world.map.scale()[a], m(a, a)) << c.map->type();
      EXPECT_EQ(world.map.translation()[a], m(3, a)) << c.map->type();
    }
  }
  // A scale OpenVDB takes but outside the validated range is refused with its reason.
  const vdb::World tiny = vdb::world_of(
      math::Transform(std::make_shared<math::ScaleMap>(math::Vec3d(1e150, 1e-150, 1))));
  EXPECT_EQ(tiny.error, world::MapError::scale_out_of_range);
}

// A rotated grid: not axis-aligned, so the ray goes to index space as OpenVDB maps it, and the
// answers are the index-space answers of that ray (checked against the index-space reference).
TEST(OpenVdbWorld, RotatedGridTracesOpenVdbsIndexSpaceRay) {
  std::mt19937_64 random(4711);
  std::printf("seed 4711\n");
  testing::TreeRecipe recipe;
  openvdb::FloatGrid::Ptr grid = random_grid(random, recipe);
  math::Transform::Ptr transform = math::Transform::createLinearTransform(0.5);
  transform->postRotate(0.3, math::X_AXIS);
  transform->postTranslate(math::Vec3d(1, 2, 3));
  grid->setTransform(transform);
  ASSERT_EQ(vdb::world_of(*grid).error, world::MapError::not_axis_aligned);
  const vdb::TreeView<openvdb::FloatTree> view(grid->tree());
  std::uint64_t active = 0;
  for (int i = 0; i < 60; ++i) {
    const Ray<double> aimed = testing::aimed_ray<double>(random, recipe, 3);
    Ray<double> world_ray;
    for (int a = 0; a < 3; ++a) {
      world_ray.origin[a] = grid->indexToWorld(math::Vec3d(aimed.origin[0], aimed.origin[1], aimed.origin[2]))[a];
      world_ray.direction[a] = transform->baseMap()->applyJacobian(
          math::Vec3d(aimed.direction[0], aimed.direction[1], aimed.direction[2]))[a];
    }
    world_ray.t0 = aimed.t0;
    world_ray.t1 = aimed.t1;
    Ray<double> index;
    ASSERT_TRUE(vdb::index_ray(grid->transform(), world_ray, index));
    const math::Vec3d expected_origin = grid->worldToIndex(
        math::Vec3d(world_ray.origin[0], world_ray.origin[1], world_ray.origin[2]));
    for (int a = 0; a < 3; ++a) EXPECT_EQ(index.origin[a], expected_origin[a]);
    const TreeReference<openvdb::FloatTree> reference(
        grid->tree(), {index.origin[0], index.origin[1], index.origin[2], index.direction[0], index.direction[1], index.direction[2]},
        index.t0, index.t1, Convention::cell);
    const auto want = reference.active_voxels();
    std::vector<ActiveEntry<double>> got;
    tree::for_each_active(view, index, Convention::cell, Tiles::expanded, [&](const ActiveEntry<double>& e) {
      got.push_back(e);
      return true;
    });
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < got.size(); ++k)
      ASSERT_TRUE(got[k].ijk == want[k].ijk && got[k].t_enter == rounded<double>(want[k].t_enter));
    active += got.size();
  }
  EXPECT_GT(active, 60u);
}

TEST(OpenVdbWorld, FrustumGridIsRefused) {
  const math::Transform::Ptr frustum = math::Transform::createFrustumTransform(
      openvdb::BBoxd(openvdb::Vec3d(0, 0, 0), openvdb::Vec3d(10, 10, 10)), 0.5, 2.0, 0.1);
  EXPECT_EQ(vdb::world_of(*frustum).error, world::MapError::not_linear);
  Ray<double> index{{7, 7, 7}, {1, 1, 1}, 0, 1};
  const Ray<double> untouched = index;
  EXPECT_FALSE(vdb::index_ray(*frustum, Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, 1}, index));
  EXPECT_EQ(index.origin, untouched.origin);
  EXPECT_EQ(std::string(world::describe(world::MapError::not_linear)), "map is not linear (frustum)");
}

// The NanoVDB copy of a ScaleTranslateMap grid: the same map from its nanovdb::Map, and the
// same world answers, bit for bit.
TEST(NanoVdbWorld, ConvertedGridHasTheSameMapAndAnswers) {
  std::mt19937_64 random(2718);
  std::printf("seed 2718\n");
  testing::TreeRecipe recipe;
  openvdb::FloatGrid::Ptr grid = random_grid(random, recipe);
  grid->setTransform(std::make_shared<math::Transform>(std::make_shared<math::ScaleTranslateMap>(
      math::Vec3d(0.1, 0.37, 2.5), math::Vec3d(0.3, -12.34, 5))));
  const auto handle = nanovdb::openToNanoVDB<nanovdb::HostBuffer, openvdb::FloatTree, float>(
      *grid, nanovdb::StatsMode::Disable);
  const auto* nano_grid = handle.grid<float>();
  ASSERT_NE(nano_grid, nullptr);
  const vdb::World open_world = vdb::world_of(*grid);
  const nano::World nano_world = nano::world_of(*nano_grid);
  ASSERT_EQ(open_world.error, world::MapError::none);
  ASSERT_EQ(nano_world.error, world::MapError::none);
  EXPECT_EQ(nano_world.map.scale(), open_world.map.scale());
  EXPECT_EQ(nano_world.map.translation(), open_world.map.translation());
  const vdb::TreeView<openvdb::FloatTree> open_view(grid->tree());
  const auto nano_view = nano::view_of(*nano_grid);
  std::uint64_t active = 0;
  for (int i = 0; i < 80; ++i)
    for (Convention convention : {Convention::cell, Convention::node}) {
      const Ray<float> ray = testing::to_world(testing::aimed_ray<float>(random, recipe, 3), open_world.map);
      const auto from_open = world_active(open_view, open_world.map, ray, convention);
      const auto from_nano = world_active(nano_view, nano_world.map, ray, convention);
      ASSERT_EQ(from_open.size(), from_nano.size()) << testing::ray_text(ray);
      for (std::size_t k = 0; k < from_open.size(); ++k)
        ASSERT_TRUE(from_open[k].ijk == from_nano[k].ijk && from_open[k].t_enter == from_nano[k].t_enter &&
                    from_open[k].t_exit == from_nano[k].t_exit)
            << testing::ray_text(ray);
      active += from_open.size();
    }
  EXPECT_GT(active, 80u);
  // A rotated map is not axis-aligned in NanoVDB either.
  nanovdb::Map rotated = nano_grid->map();
  rotated.mMatD[1] = 0.25;
  EXPECT_EQ(nano::world_of(rotated).error, world::MapError::not_axis_aligned);
  rotated.mTaperD = 0.5;
  EXPECT_EQ(nano::world_of(rotated).error, world::MapError::not_linear);
}

}  // namespace
}  // namespace celldda
