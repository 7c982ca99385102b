// Regressions nobody upstream wrote: OpenVDB issues #1500 ("Expected output of firstActive
// function in HDDA.h") and #2009 ("HDDA firstActive() bugged"): NanoVDB's firstActive nudges
// its probe 1.0001 past each HDDA step and so skips voxels the ray crosses for a short chord
// (at "specific angles"), and returns the probe time rather than the entry time. The scene of
// #1500: a FloatGrid with 1 where a voxel is not empty (here a ball of voxels with a few holes),
// rendered with rays from a pinhole camera (#1500) and rays skimming the ball's faces and edges
// (#2009); float rays, node convention (NanoVDB's RoundDown), index space. Every ray's first
// active voxel through celldda::nanovdb and celldda::openvdb must be the oracle reference's,
// with its exact entry time; NanoVDB's own firstActive is run on the same rays and its
// disagreements are counted and printed (not asserted: they are the peer's).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <nanovdb/util/HDDA.h>
#include <nanovdb/util/Ray.h>
#include <openvdb/openvdb.h>

#include "celldda_nanovdb/tree_view.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "celldda_oracle_trees/tree_reference.hpp"
#include "support/nano_copy.hpp"
#include "support/trace_list.hpp"

namespace celldda {
namespace {

constexpr std::uint64_t seed = 8202616;

// A ball of radius 12 voxels, value 1, with every 7th voxel left out (holes the rays can pass).
openvdb::FloatTree ball() {
  openvdb::FloatTree tree(0.0f);
  int n = 0;
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j)
      for (int k = -12; k <= 12; ++k)
        if (i * i + j * j + k * k <= 144 && ++n % 7 != 0) tree.setValueOn(openvdb::Coord(i, j, k), 1.0f);
  return tree;
}

struct Tally {
  int rays = 0;
  int hits = 0;
  int short_chords = 0;       // first active voxels crossed for under a quarter voxel
  int nanovdb_wrong_voxel = 0;  // firstActive's voxel is not the first active one (or none)
  int nanovdb_probe_time = 0;   // its voxel is right, its time is not the entry time
};

void check_ray(const openvdb::FloatTree& tree, const nanovdb::NanoGrid<float>& grid, const Ray<float>& ray, Tally& tally) {
  const std::string what = testing::ray_text(ray);
  const oracle::trees::TreeReference<openvdb::FloatTree> reference(
      tree, {ray.origin[0], ray.origin[1], ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2]}, ray.t0,
      ray.t1, Convention::node);
  const auto active = reference.active_voxels();
  ++tally.rays;
  const nano::TreeView<nanovdb::NanoTree<float>> nano_view(grid.tree());
  const vdb::TreeView<openvdb::FloatTree> open_view(tree);
  const auto nano_first = tree::first_active(nano_view, ray, Convention::node);
  const auto open_first = tree::first_active(open_view, ray, Convention::node);
  ASSERT_EQ(nano_first.has_value(), !active.empty()) << what;
  ASSERT_EQ(open_first.has_value(), !active.empty()) << what;
  // NanoVDB's firstActive on the same ray (it clips to the root's bounding box).
  nanovdb::Ray<float> nano_ray(nanovdb::Vec3f(ray.origin[0], ray.origin[1], ray.origin[2]),
                               nanovdb::Vec3f(ray.direction[0], ray.direction[1], ray.direction[2]), ray.t0, ray.t1);
  auto accessor = grid.getAccessor();
  nanovdb::Coord ijk;
  float t = 0;
  const bool nanovdb_found = nanovdb::firstActive(nano_ray, accessor, ijk, t);
  if (active.empty()) {
    tally.nanovdb_wrong_voxel += nanovdb_found;
    return;
  }
  ++tally.hits;
  const auto& want = active.front();
  const float t_enter = oracle::trees::rounded<float>(want.t_enter);
  EXPECT_EQ(nano_first->ijk, want.ijk) << what;
  EXPECT_EQ(nano_first->t_enter, t_enter) << what;
  EXPECT_EQ(open_first->ijk, want.ijk) << what;
  EXPECT_EQ(open_first->t_enter, t_enter) << what;
  const double length = std::sqrt(double(ray.direction[0]) * ray.direction[0] + double(ray.direction[1]) * ray.direction[1] +
                                  double(ray.direction[2]) * ray.direction[2]);
  tally.short_chords += (oracle::trees::rounded<double>(want.t_exit) - oracle::trees::rounded<double>(want.t_enter)) * length < 0.25;
  if (!nanovdb_found || Index3{ijk[0], ijk[1], ijk[2]} != want.ijk) {
    ++tally.nanovdb_wrong_voxel;
  } else if (t != t_enter) {
    ++tally.nanovdb_probe_time;
  }
}

void report(const char* name, const Tally& tally) {
  std::printf("%s: %d rays, %d with an active voxel (%d first crossed for under a quarter voxel); celldda: all "
              "exact; NanoVDB firstActive: %d wrong or missing voxels, %d right voxels at a probe time\n",
              name, tally.rays, tally.hits, tally.short_chords, tally.nanovdb_wrong_voxel, tally.nanovdb_probe_time);
}

// #1500: the picture a voxel viewer draws, rays from a pinhole camera through a 64 x 64 image.
TEST(NanoVdbFirstActiveRegressions, Issue1500PinholeCamera) {
  const openvdb::FloatTree tree = ball();
  const auto copy = testing::nano_copy<float>(tree, nanovdb::StatsMode::BBox);
  ASSERT_NE(copy.grid, nullptr);
  const float eye[3] = {40.25f, 31.5f, 27.125f};
  Tally tally;
  for (int row = 0; row < 64; ++row)
    for (int column = 0; column < 64; ++column) {
      // The image plane through the origin, across the view direction, 32 voxels wide.
      const float u = (static_cast<float>(column) - 31.5f) / 2, v = (static_cast<float>(row) - 31.5f) / 2;
      const float target[3] = {u * 0.6f - v * 0.3f, -u * 0.8f - v * 0.2f, v * 0.9f};
      Ray<float> ray{{eye[0], eye[1], eye[2]},
                     {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]}, 0, 4};
      check_ray(tree, *copy.grid, ray, tally);
      if (::testing::Test::HasFailure()) return;
    }
  report("#1500 pinhole camera", tally);
  EXPECT_GT(tally.hits, 1000);
  EXPECT_GT(tally.short_chords, 10);  // the rays meet the case the issue is about
}

// #2009: rays at the angles that make firstActive skip: nearly along an axis, skimming the
// ball's faces and edges (offsets a fraction of a voxel off the voxels' faces), seeded.
TEST(NanoVdbFirstActiveRegressions, Issue2009GrazingAngles) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  const openvdb::FloatTree tree = ball();
  const auto copy = testing::nano_copy<float>(tree, nanovdb::StatsMode::BBox);
  ASSERT_NE(copy.grid, nullptr);
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> lattice(-13, 13), axis(0, 2), sign(0, 1);
  std::uniform_real_distribution<float> tiny(-0.05f, 0.05f), fraction(0, 1);
  Tally tally;
  for (int i = 0; i < 4000; ++i) {
    const int a = axis(random);
    Ray<float> ray{};
    for (int c = 0; c < 3; ++c) {
      // Across the main axis a: on or just off a voxel face; along it: from outside the ball.
      ray.origin[c] = c == a ? (sign(random) ? 30.0f : -30.0f)
                             : static_cast<float>(lattice(random)) + (fraction(random) < 0.5f ? tiny(random) : 0.0f);
      ray.direction[c] = c == a ? (ray.origin[c] > 0 ? -1.0f : 1.0f) : tiny(random);
    }
    ray.t0 = 0;
    ray.t1 = 60;
    check_ray(tree, *copy.grid, ray, tally);
    if (::testing::Test::HasFailure()) return;
  }
  report("#2009 grazing angles", tally);
  EXPECT_GT(tally.hits, 1000);
  EXPECT_GT(tally.short_chords, 10);
}

}  // namespace
}  // namespace celldda
