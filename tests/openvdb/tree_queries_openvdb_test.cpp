// The tree queries through the OpenVDB adapter (celldda::openvdb) against the oracle's brute
// force (oracle/trees: the oracle's own exact voxel traversal near each leaf and active tile,
// filtered by OpenVDB's isValueOn): every active voxel with its times, the first active
// voxel, the spans and the nodes visited, on seeded random OpenVDB trees (a few clusters of
// leaves, active and inactive tiles at every level, negative coordinates, clusters far apart
// and near both ends of int32), random rays, both conventions, both precisions; every value
// type the adapter promises; trees that are not 5-4-3; semi-infinite rays over empty and
// tiled grids, and the ray of OpenVDB #1710 itself.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda_openvdb/tree_view.hpp"
#include "celldda_oracle_trees/tree_reference.hpp"
#include "support/tree_reference_answers.hpp"
#include "support/openvdb_tree_from_recipe.hpp"
#include "support/random_tree.hpp"
#include "support/threaded_queries.hpp"
#include "support/trace_list.hpp"
#include "support/tree_layouts.hpp"

namespace celldda {
namespace {

using oracle::trees::TreeReference;
using tree::NodeVisit;
using tree::Span;

constexpr std::uint64_t seed = 8202612;
constexpr std::size_t node_cap = 20000;  // levels with more entries are not compared

struct Tally {
  int rays = 0;
  std::uint64_t active = 0;
  std::array<std::uint64_t, 32> tiles_by_level{};  // whole-tile entries met, by log2 edge
  int node_levels_compared = 0;
  int node_levels_too_long = 0;
};

// Every query of one ray against the reference (tree_reference_answers.hpp), compared query by
// query (tree_answers.hpp).
template <class TreeT, class T>
void check_ray(const TreeT& openvdb_tree, const Ray<T>& ray, Convention convention, Tally& tally) {
  const std::string what = testing::ray_label(ray, convention);
  const vdb::TreeView<TreeT> view(openvdb_tree);
  ++tally.rays;
  const auto want = testing::reference_answers(openvdb_tree, ray, convention, node_cap);
  const auto got = testing::library_answers(view, ray, convention);
  ASSERT_EQ(testing::first_difference(got, want), "") << what;
  tally.active += got.active.size();
  for (const auto& e : got.whole) tally.tiles_by_level[e.level] += e.level > 0;
  if (want.nodes_known) tally.node_levels_compared += vdb::TreeView<TreeT>::depth;
  else ++tally.node_levels_too_long;
}

struct Layout {
  const testing::TreeLayout& place;
  int rays;  // per tree, convention and precision
};

template <class TreeT>
void check_layout(const Layout& layout, int trees) {
  std::printf("seed %llu, layout %s\n", static_cast<unsigned long long>(seed), layout.place.name);
  std::mt19937_64 random(seed);
  constexpr int depth = vdb::TreeView<TreeT>::depth;
  std::array<int, depth> tile_radius{};
  for (int k = 0; k < depth; ++k)
    tile_radius[k] = 1 << TreeReference<TreeT>::block_log2(k);  // tiles within a block or two
  Tally tally;
  for (int t = 0; t < trees; ++t) {
    const auto recipe = testing::recipe_in<depth>(random, layout.place, tile_radius);
    const TreeT openvdb_tree = testing::openvdb_tree_from<TreeT>(recipe);
    for (int i = 0; i < layout.rays; ++i)
      for (Convention convention : {Convention::cell, Convention::node}) {
        check_ray(openvdb_tree, testing::aimed_ray<double>(random, recipe, 3), convention, tally);
        check_ray(openvdb_tree, testing::aimed_ray<float>(random, recipe, 3), convention, tally);
        if (::testing::Test::HasFailure()) return;
      }
  }
  std::printf("%d rays, %llu active voxels, node levels compared %d (%d not: over %zu entries)\n",
              tally.rays, static_cast<unsigned long long>(tally.active), tally.node_levels_compared,
              tally.node_levels_too_long, node_cap);
  std::printf("active tiles met:");
  for (int k = 0; k < depth; ++k) {
    const unsigned level = TreeReference<TreeT>::block_log2(k);
    std::printf(" %llu of edge 2^%u", static_cast<unsigned long long>(tally.tiles_by_level[level]), level);
  }
  std::printf("\n");
  EXPECT_GT(tally.active, static_cast<std::uint64_t>(tally.rays));  // the rays meet the trees
  EXPECT_GT(tally.node_levels_compared, 0);
}

const Layout near_origin{testing::near_origin_layout, 12};
const Layout far_apart{testing::far_apart_layout, 6};
const Layout int32_ends{testing::int32_ends_layout, 2};

TEST(OpenVdbTreeQueries, FloatGridNearTheOrigin) { check_layout<openvdb::FloatTree>(near_origin, 4); }
TEST(OpenVdbTreeQueries, FloatGridFarApart) { check_layout<openvdb::FloatTree>(far_apart, 3); }
TEST(OpenVdbTreeQueries, FloatGridNearTheEndsOfInt32) { check_layout<openvdb::FloatTree>(int32_ends, 2); }

// Every value type the adapter promises: the same walk, other leaves.
TEST(OpenVdbTreeQueries, MaskGrid) { check_layout<openvdb::MaskTree>(near_origin, 4); }
TEST(OpenVdbTreeQueries, BoolGrid) { check_layout<openvdb::BoolTree>(near_origin, 4); }
TEST(OpenVdbTreeQueries, DoubleGrid) { check_layout<openvdb::DoubleTree>(near_origin, 4); }
TEST(OpenVdbTreeQueries, Vec3fGrid) { check_layout<openvdb::Vec3STree>(near_origin, 4); }
TEST(OpenVdbTreeQueries, PointIndexGrid) { check_layout<openvdb::tools::PointIndexTree>(near_origin, 4); }
TEST(OpenVdbTreeQueries, PointDataGrid) { check_layout<openvdb::points::PointDataTree>(near_origin, 4); }

// Other tree configurations: block sizes come from the tree's types.
TEST(OpenVdbTreeQueries, Tree4With4_3_2) { check_layout<openvdb::tree::Tree4<float, 4, 3, 2>::Type>(near_origin, 4); }
TEST(OpenVdbTreeQueries, Tree3With4_3) { check_layout<openvdb::tree::Tree3<float, 4, 3>::Type>(near_origin, 4); }
TEST(OpenVdbTreeQueries, Tree5With4_3_2_2) { check_layout<openvdb::tree::Tree5<float, 4, 3, 2, 2>::Type>(near_origin, 4); }

// One view, many threads: each query keeps its state on its own stack, so concurrent queries
// on one grid give what one thread gives.
TEST(OpenVdbTreeQueries, ManyThreadsShareOneGrid) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const auto recipe = testing::random_tree<3>(random, 3, 150, 3, 2, std::array<int, 3>{12000, 384, 24}, [](auto& r) {
    std::uniform_int_distribution<int> offset(-300, 300);
    return Index3{offset(r), offset(r), offset(r)};
  });
  const openvdb::FloatTree openvdb_tree = testing::openvdb_tree_from<openvdb::FloatTree>(recipe);
  const vdb::TreeView<openvdb::FloatTree> view(openvdb_tree);
  std::vector<Ray<double>> rays;
  for (int i = 0; i < 300; ++i) rays.push_back(testing::aimed_ray<double>(random, recipe, 3));
  testing::expect_threads_agree(view, rays);
}

TEST(OpenVdbTreeView, BlockSizesComeFromTheTreeTypes) {
  const openvdb::FloatTree standard;
  const vdb::TreeView<openvdb::FloatTree> standard_view(standard);
  EXPECT_EQ(standard_view.block_log2(0), 12u);
  EXPECT_EQ(standard_view.block_log2(1), 7u);
  EXPECT_EQ(standard_view.block_log2(2), 3u);
  using Small = openvdb::tree::Tree4<float, 4, 3, 2>::Type;
  const Small small;
  const vdb::TreeView<Small> small_view(small);
  EXPECT_EQ(small_view.block_log2(0), 9u);
  EXPECT_EQ(small_view.block_log2(1), 5u);
  EXPECT_EQ(small_view.block_log2(2), 2u);
}

// OpenVDB #1710: a semi-infinite ray (t1 = inf) over an empty grid ends at once with nothing;
// over a tiled grid it gives the reference's answers for t1 = the largest finite T.
TEST(OpenVdbTreeQueries, SemiInfiniteRays) {
  const openvdb::FloatGrid empty;
  const auto empty_view = vdb::view_of(empty);
  const Ray<float> ray{{0.5f, -3.25f, 7}, {0.25f, 1, -0.5f}, 0, std::numeric_limits<float>::infinity()};
  int visits = 0;
  tree::for_each_node(empty_view, ray, Convention::cell, [&](const NodeVisit<float>&) {
    ++visits;
    return true;
  });
  EXPECT_EQ(visits, 0);
  EXPECT_FALSE(tree::first_active(empty_view, ray, Convention::node).has_value());

  openvdb::FloatTree tiled;
  tiled.addTile(3, openvdb::Coord(0, 0, 0), 1.0f, true);         // a root tile, voxels 0 .. 4095
  tiled.addTile(2, openvdb::Coord(-128, 0, 0), 1.0f, true);      // a 128^3 tile beside it
  tiled.setValueOn(openvdb::Coord(-300, 5, 9), 1.0f);            // and one voxel further out
  Tally tally;
  for (Convention convention : {Convention::cell, Convention::node}) {
    check_ray(tiled, Ray<float>{{-400.25f, 5.125f, 9.0625f}, {1, 0.0078125f, 0.00390625f}, 0, std::numeric_limits<float>::infinity()}, convention, tally);
    check_ray(tiled, Ray<double>{{-400.25, 5.125, 9.0625}, {1, 0.0078125, 0.00390625}, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}, convention, tally);
  }
  EXPECT_GT(tally.active, 4096u);  // the root tile's voxels, expanded
}

// OpenVDB #1710 as the issue states it: math::Ray's defaults (origin 0, direction +x, t0 =
// 1e-9, t1 = DBL_MAX), which VolumeHDDA marches forever over an empty grid. Here: over an empty
// grid nothing is visited; over a grid whose content lies behind the ray, nothing; over a root
// tile at the origin and one 2^20 voxels further along x, exactly the 257 root blocks of the
// tree's bounds on the ray are visited at the top level, and the walk ends there.
TEST(OpenVdbTreeQueries, SemiInfiniteRayOfIssue1710) {
  const Ray<double> ray{{0, 0, 0}, {1, 0, 0}, 1e-9, std::numeric_limits<double>::max()};
  const Ray<float> ray_f{{0, 0, 0}, {1, 0, 0}, 1e-9f, std::numeric_limits<float>::infinity()};
  const auto count_nodes = [](const auto& view, const auto& r, std::array<int, 32>& by_level) {
    by_level.fill(0);
    int visits = 0;
    using T = std::decay_t<decltype(r.t0)>;
    const auto result = tree::for_each_node(view, r, Convention::node, [&](const NodeVisit<T>& v) {
      ++visits;
      ++by_level[v.level];
      return true;
    });
    EXPECT_EQ(result.error, RayError::none);
    return visits;
  };
  std::array<int, 32> by_level{};
  const openvdb::FloatTree empty;
  EXPECT_EQ(count_nodes(vdb::TreeView<openvdb::FloatTree>(empty), ray, by_level), 0);
  EXPECT_EQ(count_nodes(vdb::TreeView<openvdb::FloatTree>(empty), ray_f, by_level), 0);

  openvdb::FloatTree behind;
  behind.addTile(3, openvdb::Coord(-8192, 0, 0), 1.0f, true);
  behind.setValueOn(openvdb::Coord(-5, 3, 0), 1.0f);
  EXPECT_EQ(count_nodes(vdb::TreeView<openvdb::FloatTree>(behind), ray, by_level), 0);

  openvdb::FloatTree tiled;
  tiled.addTile(3, openvdb::Coord(0, 0, 0), 1.0f, true);
  tiled.addTile(3, openvdb::Coord(1 << 20, 0, 0), 1.0f, true);
  const vdb::TreeView<openvdb::FloatTree> tiled_view(tiled);
  for (int precision = 0; precision < 2; ++precision) {
    const int visits = precision == 0 ? count_nodes(tiled_view, ray, by_level) : count_nodes(tiled_view, ray_f, by_level);
    EXPECT_EQ(visits, (1 << 20) / 4096 + 1);
    EXPECT_EQ(by_level[12], (1 << 20) / 4096 + 1);
  }
  int spans = 0;
  tree::for_each_span(tiled_view, ray, Convention::node, [&](const Span<double>& s) {
    EXPECT_EQ(s.t_enter, spans == 0 ? 1e-9 : double(1 << 20));
    EXPECT_EQ(s.t_exit, spans == 0 ? 4096.0 : double((1 << 20) + 4096));
    ++spans;
    return true;
  });
  EXPECT_EQ(spans, 2);
}

}  // namespace
}  // namespace celldda
