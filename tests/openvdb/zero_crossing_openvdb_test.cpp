// The zero crossing through the OpenVDB adapter (celldda::openvdb) against the oracle's tree
// reference (its own exact voxel list, values read with OpenVDB's getValue): level-set spheres
// from tools::createLevelSetSphere (radii, centres, voxel sizes, half-widths), seeded rays from
// outside, from inside and grazing, both conventions, both precisions; the refined hit within
// its stated bound of the sphere's exact distance; start values +-0 and NaN; values read
// through the adapter equal to OpenVDB's at voxels, tiles and the background; and which views
// offer values at all.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda_openvdb/tree_view.hpp"
#include "support/level_set_spheres.hpp"
#include "support/zero_crossing_check.hpp"
#include "world/world_support.hpp"

namespace celldda {
namespace {

using testing::CrossingTally;
using testing::RayKind;
using testing::Sphere;
using testing::SphereSpec;

constexpr std::uint64_t seed = 8202614;

// Values only for trees of scalars.
static_assert(tree::has_values_v<vdb::TreeView<openvdb::FloatTree>>);
static_assert(tree::has_values_v<vdb::TreeView<openvdb::DoubleTree>>);
static_assert(tree::has_values_v<vdb::TreeView<openvdb::Int32Tree>>);
static_assert(!tree::has_values_v<vdb::TreeView<openvdb::BoolTree>>);
static_assert(!tree::has_values_v<vdb::TreeView<openvdb::MaskTree>>);
static_assert(!tree::has_values_v<vdb::TreeView<openvdb::Vec3STree>>);
static_assert(!tree::has_values_v<vdb::TreeView<openvdb::tools::PointIndexTree>>);
static_assert(!tree::has_values_v<vdb::TreeView<openvdb::points::PointDataTree>>);

const SphereSpec spheres[] = {
    {5.0f, {20.0f, 0.0f, 0.0f}, 0.5f, 2.0f},      // TestLevelSetRayIntersector's first sphere
    {5.0f, {0.0f, 20.0f, 0.0f}, 1.5f, 2.0f},      // a voxel size that is no power of two
    {10.0f, {0.0f, 0.0f, 0.0f}, 1.0f, 3.0f},      // centred on the origin: negative coordinates
    {7.3f, {-3.1f, 2.2f, 40.7f}, 0.37f, 3.0f},    // nothing on the lattice
    {60.0f, {1000.5f, -2000.25f, 3.0f}, 1.0f, 2.5f},  // larger, far from the origin
};

TEST(OpenVdbZeroCrossing, LevelSetSpheresAgainstTheReference) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  CrossingTally tally;
  for (const SphereSpec& spec : spheres) {
    const Sphere sphere(spec);
    const auto view = vdb::view_of(*sphere.grid);
    for (RayKind kind : {RayKind::outside, RayKind::inside, RayKind::grazing})
      for (int i = 0; i < 12; ++i)
        for (Convention convention : {Convention::cell, Convention::node}) {
          testing::check_crossing(view, sphere.grid->tree(), &sphere, testing::sphere_ray<double>(random, sphere, kind),
                                  convention, tally);
          testing::check_crossing(view, sphere.grid->tree(), &sphere, testing::sphere_ray<float>(random, sphere, kind),
                                  convention, tally);
          if (::testing::Test::HasFailure()) return;
        }
  }
  std::printf("%d rays: %d crossings (%d with a voxel before, %d refined hits checked, worst %.3f of the bound), "
              "%d without\n",
              tally.rays, tally.found, tally.with_before, tally.refined, tally.worst_ratio, tally.none);
  // Outside and inside rays cross (every outside ray is aimed inside the sphere).
  EXPECT_GT(tally.found, tally.rays / 2);
  EXPECT_GT(tally.refined, tally.rays / 2);
  EXPECT_GT(tally.none, 0);  // some grazing rays pass outside the surface
}

// World rays (world_tree.hpp's overload) through random anisotropic maps over the same trees:
// the reference traces the world line through the oracle's own exact map.
TEST(OpenVdbZeroCrossing, WorldRaysThroughAnisotropicMapsAgainstTheReference) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed + 1));
  std::mt19937_64 random(seed + 1);
  CrossingTally tally;
  for (const SphereSpec& spec : spheres) {
    const Sphere sphere(spec);
    const auto view = vdb::view_of(*sphere.grid);
    for (RayKind kind : {RayKind::outside, RayKind::inside, RayKind::grazing})
      for (int i = 0; i < 4; ++i) {
        const world::AxisMap map = testing::random_map(random);
        for (Convention convention : {Convention::cell, Convention::node}) {
          testing::check_crossing(view, sphere.grid->tree(), nullptr,
                                  testing::to_world(testing::sphere_ray<double>(random, sphere, kind), map),
                                  convention, tally, &map);
          testing::check_crossing(view, sphere.grid->tree(), nullptr,
                                  testing::to_world(testing::sphere_ray<float>(random, sphere, kind), map),
                                  convention, tally, &map);
          if (::testing::Test::HasFailure()) return;
        }
      }
  }
  std::printf("%d world rays: %d crossings, %d without\n", tally.rays, tally.found, tally.none);
  EXPECT_GT(tally.found, tally.rays / 2);
}

// A ray starting at a voxel whose value is +-0 or NaN searches nothing: no sign to differ from.
TEST(OpenVdbZeroCrossing, StartValuesWithoutASign) {
  for (float start : {0.0f, -0.0f, std::numeric_limits<float>::quiet_NaN()}) {
    openvdb::FloatTree tree(1.0f);
    tree.setValueOn(openvdb::Coord(0, 0, 0), start);
    tree.setValueOn(openvdb::Coord(3, 0, 0), -2.0f);
    const vdb::TreeView<openvdb::FloatTree> view(tree);
    const Ray<double> ray{{0.25, 0.5, 0.5}, {1, 0, 0}, 0, 10};
    const auto got = tree::first_zero_crossing(view, ray, Convention::node);
    EXPECT_EQ(got.outcome, std::isnan(start) ? tree::CrossingOutcome::start_nan : tree::CrossingOutcome::start_zero);
    EXPECT_EQ(got.start_ijk, (Index3{0, 0, 0}));
    // Started one voxel later (value 1, the background of an inactive voxel), it crosses at 3.
    const auto later = tree::first_zero_crossing(view, Ray<double>{{1.25, 0.5, 0.5}, {1, 0, 0}, 0, 10}, Convention::node);
    ASSERT_EQ(later.outcome, tree::CrossingOutcome::found);
    EXPECT_EQ(later.crossing.entry.ijk, (Index3{3, 0, 0}));
    EXPECT_EQ(later.crossing.entry.t_enter, 1.75);
    EXPECT_EQ(later.crossing.value, -2.0f);
    EXPECT_FALSE(later.has_before);  // no active voxel of value > 0 before it
  }
}

// Active voxels of value +-0 or NaN never cross, and inactive voxels are never compared, even
// with the opposite sign; a voxel just grazed (a zero-length entry) crosses like any other.
TEST(OpenVdbZeroCrossing, WhatCountsAsACrossing) {
  openvdb::FloatTree tree(1.0f);
  tree.setValueOn(openvdb::Coord(1, 0, 0), 0.0f);
  tree.setValueOn(openvdb::Coord(2, 0, 0), std::numeric_limits<float>::quiet_NaN());
  tree.setValueOff(openvdb::Coord(3, 0, 0), -5.0f);  // inactive: passed over
  tree.setValueOn(openvdb::Coord(4, 0, 0), 0.5f);     // same sign: the voxel before
  tree.setValueOn(openvdb::Coord(6, 0, 0), -0.25f);   // the crossing
  const vdb::TreeView<openvdb::FloatTree> view(tree);
  const Ray<float> ray{{0.5f, 0.5f, 0.5f}, {1, 0, 0}, 0, 100};
  const auto got = tree::first_zero_crossing(view, ray, Convention::node);
  ASSERT_EQ(got.outcome, tree::CrossingOutcome::found);
  EXPECT_EQ(got.start_value, 1.0f);  // the inactive voxel where the ray starts
  EXPECT_EQ(got.crossing.entry.ijk, (Index3{6, 0, 0}));
  EXPECT_EQ(got.crossing.entry.t_enter, 5.5f);
  ASSERT_TRUE(got.has_before);
  EXPECT_EQ(got.before.entry.ijk, (Index3{4, 0, 0}));
  // The refinement: samples at the chords' midpoints 4 (value 0.5) and 6 (value -0.25).
  const auto hit = tree::refine_crossing(got, ray, Convention::node);
  EXPECT_EQ(hit.t, 4.0 + 2.0 * (0.5 / 0.75));
  // A zero-length entry (contract section 3): o = (7.5, 0.5, 0.5), d = (-1, 1, 0) reaches x = 7
  // and y = 1 at t = 0.5; at that instant floor gives (7, 1, 0) (y already has its new index,
  // x still its old one), passed for no time between (7, 0, 0) and (6, 1, 0).
  openvdb::FloatTree grazed(1.0f);
  grazed.setValueOn(openvdb::Coord(7, 1, 0), -1.0f);
  const vdb::TreeView<openvdb::FloatTree> grazed_view(grazed);
  const Ray<double> diagonal{{7.5, 0.5, 0.5}, {-1, 1, 0}, 0, 2};
  const auto touch = tree::first_zero_crossing(grazed_view, diagonal, Convention::node);
  ASSERT_EQ(touch.outcome, tree::CrossingOutcome::found);
  EXPECT_EQ(touch.crossing.entry.ijk, (Index3{7, 1, 0}));
  EXPECT_EQ(touch.crossing.entry.t_enter, 0.5);
  EXPECT_EQ(touch.crossing.entry.t_exit, 0.5);
}

// value_at through the adapter is OpenVDB's getValue: voxels of leaves (active or not), tiles
// at every level, the background, and a negative background region from signedFloodFill.
TEST(OpenVdbTreeView, ValuesAreOpenVdbs) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  const Sphere sphere(SphereSpec{10.0f, {0.0f, 0.0f, 0.0f}, 0.125f, 3.0f});  // interior tiles of -background
  openvdb::FloatTree& tree = sphere.grid->tree();
  tree.addTile(3, openvdb::Coord(8192, 0, 0), 7.0f, true);
  tree.addTile(2, openvdb::Coord(-4096, 128, 0), -3.0f, false);
  tree.addTile(1, openvdb::Coord(-4096, 0, 0), 2.5f, true);
  const vdb::TreeView<openvdb::FloatTree> view(tree);
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> near(-130, 130), far(-5000, 13000);
  int tiles = 0, negative = 0;
  for (int i = 0; i < 20000; ++i) {
    const bool close = i % 2 == 0;
    const Index3 ijk{close ? near(random) : far(random), close ? near(random) : near(random) + 64, near(random)};
    const openvdb::Coord xyz(ijk[0], ijk[1], ijk[2]);
    ASSERT_EQ(tree::value_at(view, ijk), tree.getValue(xyz)) << ijk[0] << " " << ijk[1] << " " << ijk[2];
    tiles += tree.getValueDepth(xyz) < 3;
    negative += tree.getValue(xyz) < 0;
  }
  EXPECT_GT(tiles, 1000);
  EXPECT_GT(negative, 500);  // about 1200: the sphere fills 12% of the near box
}

}  // namespace
}  // namespace celldda
