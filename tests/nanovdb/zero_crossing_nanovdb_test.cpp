// The zero crossing through the NanoVDB adapter (celldda::nanovdb) on level-set spheres made
// with tools::createLevelSetSphere and copied with nanovdb::openToNanoVDB (no statistics, see
// support/nano_copy.hpp): identical, bit for bit, to the OpenVDB adapter's answer on every ray
// (outside, inside, grazing; both conventions, both precisions), and against the oracle's tree
// reference over the OpenVDB source with the refined hit within its bound; values read through
// the NanoVDB adapter equal to OpenVDB's; and which NanoVDB views offer values at all.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <nanovdb/NanoVDB.h>
#include <openvdb/openvdb.h>

#include "celldda_nanovdb/tree_view.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "support/level_set_spheres.hpp"
#include "support/nano_copy.hpp"
#include "support/zero_crossing_check.hpp"

namespace celldda {
namespace {

using testing::CrossingTally;
using testing::RayKind;
using testing::Sphere;
using testing::SphereSpec;

constexpr std::uint64_t seed = 8202615;

static_assert(tree::has_values_v<nano::TreeView<nanovdb::NanoTree<float>>>);
static_assert(tree::has_values_v<nano::TreeView<nanovdb::NanoTree<double>>>);
static_assert(tree::has_values_v<nano::TreeView<nanovdb::NanoTree<nanovdb::Fp16>>>);
static_assert(!tree::has_values_v<nano::TreeView<nanovdb::NanoTree<nanovdb::ValueMask>>>);
static_assert(!tree::has_values_v<nano::TreeView<nanovdb::NanoTree<bool>>>);
static_assert(!tree::has_values_v<nano::TreeView<nanovdb::NanoTree<nanovdb::Vec3f>>>);
static_assert(!tree::has_values_v<nano::TreeView<nanovdb::NanoTree<nanovdb::ValueIndex>>>);

template <class T>
bool same(T a, T b) {
  return (a == b && std::signbit(a) == std::signbit(b)) || (a != a && b != b);
}
template <class T, class V>
bool same(const tree::ValuedEntry<T, V>& a, const tree::ValuedEntry<T, V>& b) {
  return a.entry.ijk == b.entry.ijk && same(a.entry.t_enter, b.entry.t_enter) && same(a.entry.t_exit, b.entry.t_exit) &&
         same(a.value, b.value);
}

template <class T, class V>
void expect_same(const tree::ZeroCrossing<T, V>& nano, const tree::ZeroCrossing<T, V>& open, const Ray<T>& ray,
                 Convention convention) {
  const std::string what = testing::crossing_label(ray, convention);
  EXPECT_EQ(nano.outcome, open.outcome) << what;
  EXPECT_EQ(nano.error, open.error) << what;
  if (nano.outcome == tree::CrossingOutcome::missed) return;
  EXPECT_EQ(nano.start_ijk, open.start_ijk) << what;
  EXPECT_TRUE(same(nano.t_start, open.t_start)) << what;
  EXPECT_TRUE(same(nano.start_value, open.start_value)) << what;
  if (nano.outcome != tree::CrossingOutcome::found) return;
  EXPECT_TRUE(same(nano.crossing, open.crossing)) << what;
  EXPECT_EQ(nano.has_before, open.has_before) << what;
  if (nano.has_before) {
    EXPECT_TRUE(same(nano.before, open.before)) << what;
  }
}

const SphereSpec spheres[] = {
    {5.0f, {20.0f, 0.0f, 0.0f}, 0.5f, 2.0f},
    {10.0f, {0.0f, 0.0f, 0.0f}, 1.0f, 3.0f},
    {7.3f, {-3.1f, 2.2f, 40.7f}, 0.37f, 3.0f},
};

TEST(NanoVdbZeroCrossing, LevelSetSpheresSameAsOpenVdbAndTheReference) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  CrossingTally tally;
  int compared = 0;
  for (const SphereSpec& spec : spheres) {
    const Sphere sphere(spec);
    const auto copy = testing::nano_copy<float>(sphere.grid->tree());
    ASSERT_NE(copy.tree, nullptr);
    const nano::TreeView<nanovdb::NanoTree<float>> nano_view(*copy.tree);
    const auto open_view = vdb::view_of(*sphere.grid);
    for (RayKind kind : {RayKind::outside, RayKind::inside, RayKind::grazing})
      for (int i = 0; i < 8; ++i)
        for (Convention convention : {Convention::cell, Convention::node}) {
          const auto ray_d = testing::sphere_ray<double>(random, sphere, kind);
          const auto ray_f = testing::sphere_ray<float>(random, sphere, kind);
          expect_same(tree::first_zero_crossing(nano_view, ray_d, convention),
                      tree::first_zero_crossing(open_view, ray_d, convention), ray_d, convention);
          expect_same(tree::first_zero_crossing(nano_view, ray_f, convention),
                      tree::first_zero_crossing(open_view, ray_f, convention), ray_f, convention);
          compared += 2;
          if (i < 3) {  // the OpenVDB test checks the OpenVDB side against the reference on every ray
            testing::check_crossing(nano_view, sphere.grid->tree(), &sphere, ray_d, convention, tally);
            testing::check_crossing(nano_view, sphere.grid->tree(), &sphere, ray_f, convention, tally);
          }
          if (::testing::Test::HasFailure()) return;
        }
  }
  std::printf("%d rays identical through both adapters; %d against the reference: %d crossings, %d refined\n",
              compared, tally.rays, tally.found, tally.refined);
  EXPECT_GT(tally.found, tally.rays / 2);
  EXPECT_GT(tally.refined, tally.rays / 2);
}

// value_at through the NanoVDB adapter is OpenVDB's getValue on the source: leaf voxels (active
// or not), tiles at every level (signedFloodFill's interior tiles among them), the background.
TEST(NanoVdbTreeView, ValuesAreTheSourcesValues) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  const Sphere sphere(SphereSpec{10.0f, {0.0f, 0.0f, 0.0f}, 0.125f, 3.0f});
  openvdb::FloatTree& tree = sphere.grid->tree();
  tree.addTile(3, openvdb::Coord(8192, 0, 0), 7.0f, true);
  tree.addTile(2, openvdb::Coord(-4096, 128, 0), -3.0f, false);
  tree.addTile(1, openvdb::Coord(-4096, 0, 0), 2.5f, true);
  const auto copy = testing::nano_copy<float>(tree);
  ASSERT_NE(copy.tree, nullptr);
  const nano::TreeView<nanovdb::NanoTree<float>> view(*copy.tree);
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> near(-130, 130), far(-5000, 13000);
  int tiles = 0;
  for (int i = 0; i < 20000; ++i) {
    const bool close = i % 2 == 0;
    const Index3 ijk{close ? near(random) : far(random), close ? near(random) : near(random) + 64, near(random)};
    const openvdb::Coord xyz(ijk[0], ijk[1], ijk[2]);
    ASSERT_EQ(tree::value_at(view, ijk), tree.getValue(xyz)) << ijk[0] << " " << ijk[1] << " " << ijk[2];
    tiles += tree.getValueDepth(xyz) < 3;
  }
  EXPECT_GT(tiles, 1000);
}

}  // namespace
}  // namespace celldda
