// One grid, two adapters: seeded random OpenVDB trees (tests/support's recipes: clusters of
// leaves, active and inactive tiles at every level, negative coordinates, clusters far apart
// and near both ends of int32) converted with nanovdb::openToNanoVDB, random rays in both
// conventions and both precisions, and every query (active voxels with their times, whole
// tiles, the first active voxel, the spans, the nodes visited) required identical, bit for
// bit, through celldda::nanovdb and celldda::openvdb; for FloatGrid, DoubleGrid, BoolGrid,
// MaskGrid and Vec3fGrid. (Not Fp16 yet: NanoVDB 32.4's quantizer divides by a leaf's value
// range, 0 for a leaf of equal values, and UBSan stops on the NaN it casts, OpenToNanoVDB.h:931;
// it needs trees whose leaves' values vary.) The NanoVDB answers are
// also checked against the oracle's tree reference on some rays, and semi-infinite rays over
// empty and tiled NanoVDB grids end at once (OpenVDB #1710).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nanovdb/util/OpenToNanoVDB.h>
#include <openvdb/openvdb.h>

#include "celldda/tree/view_support.hpp"
#include "celldda_nanovdb/tree_view.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "celldda_oracle_trees/tree_reference.hpp"
#include "support/nano_copy.hpp"
#include "support/openvdb_tree_from_recipe.hpp"
#include "support/random_tree.hpp"
#include "support/threaded_queries.hpp"
#include "support/trace_list.hpp"
#include "support/tree_layouts.hpp"

namespace celldda {
namespace {

using oracle::trees::rounded;
using oracle::trees::TreeReference;
using tree::ActiveEntry;
using tree::NodeVisit;
using tree::Span;
using tree::Tiles;

constexpr std::uint64_t seed = 8202613;

using testing::nano_copy;
using testing::NanoBuildOf;

// Everything the queries say about one ray.
template <class T>
struct Answers {
  tree::QueryResult result;
  std::vector<ActiveEntry<T>> active;
  std::vector<ActiveEntry<T>> whole;
  std::optional<ActiveEntry<T>> first;
  std::vector<Span<T>> spans;
  std::vector<NodeVisit<T>> nodes;
  int calls_before_stop = 0;
};

template <class T, class View>
Answers<T> answers_of(const View& view, const Ray<T>& ray, Convention convention) {
  Answers<T> a;
  a.result = tree::for_each_active(view, ray, convention, Tiles::expanded, [&](const ActiveEntry<T>& e) {
    a.active.push_back(e);
    return true;
  });
  tree::for_each_active(view, ray, convention, Tiles::whole, [&](const ActiveEntry<T>& e) {
    a.whole.push_back(e);
    return true;
  });
  a.first = tree::first_active(view, ray, convention);
  tree::for_each_span(view, ray, convention, [&](const Span<T>& s) {
    a.spans.push_back(s);
    return true;
  });
  tree::for_each_node(view, ray, convention, [&](const NodeVisit<T>& v) {
    a.nodes.push_back(v);
    return true;
  });
  tree::for_each_active(view, ray, convention, Tiles::expanded, [&](const ActiveEntry<T>&) {
    ++a.calls_before_stop;
    return false;
  });
  return a;
}

// Identical: the same value and the same sign of zero.
template <class T>
bool same(T a, T b) {
  return a == b && std::signbit(a) == std::signbit(b);
}
template <class T>
bool same(const ActiveEntry<T>& a, const ActiveEntry<T>& b) {
  return a.ijk == b.ijk && a.level == b.level && same(a.t_enter, b.t_enter) && same(a.t_exit, b.t_exit);
}
template <class T>
bool same(const Span<T>& a, const Span<T>& b) {
  return same(a.t_enter, b.t_enter) && same(a.t_exit, b.t_exit);
}
template <class T>
bool same(const NodeVisit<T>& a, const NodeVisit<T>& b) {
  return a.origin == b.origin && a.level == b.level && a.state == b.state && same(a.t_enter, b.t_enter) &&
         same(a.t_exit, b.t_exit);
}
template <class E>
bool same(const std::vector<E>& a, const std::vector<E>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const E& x, const E& y) { return same(x, y); });
}

struct Tally {
  int rays = 0;
  std::uint64_t active = 0;
  std::uint64_t tiles = 0;  // whole-tile entries of level > 0
  std::uint64_t nodes = 0;
  std::uint64_t spans = 0;
};

template <class T>
void expect_same(const Answers<T>& nano, const Answers<T>& open, const std::string& what) {
  EXPECT_EQ(nano.result.error, open.result.error) << what;
  EXPECT_EQ(nano.result.stopped, open.result.stopped) << what;
  EXPECT_TRUE(same(nano.active, open.active)) << what << ": active voxels, " << nano.active.size() << " vs " << open.active.size();
  EXPECT_TRUE(same(nano.whole, open.whole)) << what << ": whole tiles, " << nano.whole.size() << " vs " << open.whole.size();
  EXPECT_EQ(nano.first.has_value(), open.first.has_value()) << what;
  if (nano.first && open.first) {
    EXPECT_TRUE(same(*nano.first, *open.first)) << what << ": first active";
  }
  EXPECT_TRUE(same(nano.spans, open.spans)) << what << ": spans, " << nano.spans.size() << " vs " << open.spans.size();
  EXPECT_TRUE(same(nano.nodes, open.nodes)) << what << ": nodes, " << nano.nodes.size() << " vs " << open.nodes.size();
  EXPECT_EQ(nano.calls_before_stop, open.calls_before_stop) << what;
}

// The NanoVDB answers' active voxels against the oracle's reference over the OpenVDB tree.
// t1 = +inf is the largest finite T, as the library takes it (tree_dda.hpp).
template <class OpenTreeT, class T>
void expect_reference(const OpenTreeT& openvdb_tree, const Answers<T>& nano, const Ray<T>& ray,
                      Convention convention, const std::string& what) {
  constexpr T largest = std::numeric_limits<T>::max();
  const double t0 = std::max<double>(ray.t0, -largest), t1 = std::min<double>(ray.t1, largest);
  const TreeReference<OpenTreeT> reference(
      openvdb_tree, {ray.origin[0], ray.origin[1], ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2]},
      t0, t1, convention);
  const auto want = reference.active_voxels();
  ASSERT_EQ(nano.active.size(), want.size()) << what << ": reference";
  for (std::size_t i = 0; i < want.size(); ++i)
    ASSERT_TRUE(nano.active[i].ijk == want[i].ijk && nano.active[i].t_enter == rounded<T>(want[i].t_enter) &&
                nano.active[i].t_exit == rounded<T>(want[i].t_exit))
        << what << ": reference entry " << i;
  const auto want_spans = reference.spans(want);
  ASSERT_EQ(nano.spans.size(), want_spans.size()) << what << ": reference spans";
  for (std::size_t i = 0; i < want_spans.size(); ++i)
    ASSERT_TRUE(nano.spans[i].t_enter == rounded<T>(want_spans[i].t_enter) &&
                nano.spans[i].t_exit == rounded<T>(want_spans[i].t_exit))
        << what << ": reference span " << i;
}

template <class OpenTreeT, class NanoTreeT, class T>
void check_ray(const OpenTreeT& openvdb_tree, const NanoTreeT& nano_tree, const Ray<T>& ray,
               Convention convention, bool against_reference, Tally& tally) {
  const std::string what = testing::ray_label(ray, convention);
  const nano::TreeView<NanoTreeT> nano_view(nano_tree);
  const vdb::TreeView<OpenTreeT> open_view(openvdb_tree);
  const Answers<T> nano = answers_of(nano_view, ray, convention);
  const Answers<T> open = answers_of(open_view, ray, convention);
  ++tally.rays;
  tally.active += nano.active.size();
  tally.nodes += nano.nodes.size();
  tally.spans += nano.spans.size();
  for (const auto& e : nano.whole) tally.tiles += e.level > 0;
  expect_same(nano, open, what);
  if (against_reference) expect_reference(openvdb_tree, nano, ray, convention, what);
}

// Both views' box of active voxels is the box of the tree's active values (voxels, and tiles
// whole) as OpenVDB's value iterator lists them; the NanoVDB one is read off the copy's masks
// (a copy made without statistics, so it has no bounding boxes of its own).
template <class OpenTreeT, class NanoTreeT>
void expect_active_bounds(const OpenTreeT& openvdb_tree, const NanoTreeT& nano_tree) {
  tree::VoxelBox want;
  for (auto value = openvdb_tree.cbeginValueOn(); value; ++value) {
    const openvdb::CoordBBox box = value.getBoundingBox();
    want.include(Index3{box.min()[0], box.min()[1], box.min()[2]}, Index3{box.max()[0], box.max()[1], box.max()[2]});
  }
  Index3 want_lo{}, want_hi{}, lo{}, hi{};
  const bool any = want.get(want_lo, want_hi);
  ASSERT_EQ(nano::TreeView<NanoTreeT>(nano_tree).active_bounds(lo, hi), any);
  if (any) {
    EXPECT_EQ(lo, want_lo);
    EXPECT_EQ(hi, want_hi);
  }
  ASSERT_EQ(vdb::TreeView<OpenTreeT>(openvdb_tree).active_bounds(lo, hi), any);
  if (any) {
    EXPECT_EQ(lo, want_lo);
    EXPECT_EQ(hi, want_hi);
  }
}

struct Layout {
  const testing::TreeLayout& place;
  int rays;  // per tree, convention and precision
};

template <class OpenTreeT, class NanoBuildT = NanoBuildOf<OpenTreeT>>
void check_layout(const Layout& layout, int trees) {
  std::printf("seed %llu, layout %s\n", static_cast<unsigned long long>(seed), layout.place.name);
  std::mt19937_64 random(seed);
  constexpr int depth = nano::TreeView<nanovdb::NanoTree<NanoBuildT>>::depth;
  static_assert(depth == vdb::TreeView<OpenTreeT>::depth, "NanoVDB keeps the tree's depth");
  std::array<int, depth> tile_radius{};
  for (int k = 0; k < depth; ++k) tile_radius[k] = 1 << TreeReference<OpenTreeT>::block_log2(k);
  Tally tally;
  for (int t = 0; t < trees; ++t) {
    const auto recipe = testing::recipe_in<depth>(random, layout.place, tile_radius);
    const OpenTreeT openvdb_tree = testing::openvdb_tree_from<OpenTreeT>(recipe);
    const auto copy = nano_copy<NanoBuildT>(openvdb_tree);
    ASSERT_NE(copy.tree, nullptr) << "openToNanoVDB gave no grid of the expected type";
    expect_active_bounds(openvdb_tree, *copy.tree);
    for (int i = 0; i < layout.rays; ++i)
      for (Convention convention : {Convention::cell, Convention::node}) {
        const bool against_reference = i < 2;  // the OpenVDB test checks the OpenVDB side on every ray
        check_ray(openvdb_tree, *copy.tree, testing::aimed_ray<double>(random, recipe, 3), convention, against_reference, tally);
        check_ray(openvdb_tree, *copy.tree, testing::aimed_ray<float>(random, recipe, 3), convention, against_reference, tally);
        if (::testing::Test::HasFailure()) return;
      }
  }
  std::printf("%d rays: %llu active voxels, %llu whole tiles, %llu spans, %llu nodes, all identical\n", tally.rays,
              static_cast<unsigned long long>(tally.active), static_cast<unsigned long long>(tally.tiles),
              static_cast<unsigned long long>(tally.spans), static_cast<unsigned long long>(tally.nodes));
  EXPECT_GT(tally.active, static_cast<std::uint64_t>(tally.rays));  // the rays meet the trees
  EXPECT_GT(tally.tiles, 0u);
}

const Layout near_origin{testing::near_origin_layout, 10};
const Layout far_apart{testing::far_apart_layout, 5};
const Layout int32_ends{testing::int32_ends_layout, 2};

TEST(NanoVdbSameAnswers, FloatGridNearTheOrigin) { check_layout<openvdb::FloatTree>(near_origin, 3); }
TEST(NanoVdbSameAnswers, FloatGridFarApart) { check_layout<openvdb::FloatTree>(far_apart, 2); }
TEST(NanoVdbSameAnswers, FloatGridNearTheEndsOfInt32) { check_layout<openvdb::FloatTree>(int32_ends, 1); }
TEST(NanoVdbSameAnswers, DoubleGrid) { check_layout<openvdb::DoubleTree>(near_origin, 2); }
TEST(NanoVdbSameAnswers, BoolGrid) { check_layout<openvdb::BoolTree>(near_origin, 2); }
TEST(NanoVdbSameAnswers, MaskGrid) { check_layout<openvdb::MaskTree>(near_origin, 2); }
TEST(NanoVdbSameAnswers, Vec3fGrid) { check_layout<openvdb::Vec3STree>(near_origin, 2); }

TEST(NanoVdbTreeView, BlockSizesComeFromTheTreeTypes) {
  const auto copy = nano_copy<float>(openvdb::FloatTree());
  ASSERT_NE(copy.tree, nullptr);
  const nano::TreeView<nanovdb::NanoTree<float>> view(*copy.tree);
  using Upper = nanovdb::NanoUpper<float>;
  using Lower = nanovdb::NanoLower<float>;
  using Leaf = nanovdb::NanoLeaf<float>;
  EXPECT_EQ(view.block_log2(0), Upper::TOTAL);
  EXPECT_EQ(view.block_log2(1), Lower::TOTAL);
  EXPECT_EQ(view.block_log2(2), Leaf::TOTAL);
  EXPECT_EQ(view.block_log2(0), Upper::LOG2DIM + Lower::LOG2DIM + Leaf::LOG2DIM);
}

// One view, many threads: each query keeps its state on its own stack, so concurrent queries
// on one NanoVDB grid give what one thread gives.
TEST(NanoVdbTreeView, ManyThreadsShareOneGrid) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const auto recipe = testing::random_tree<3>(random, 3, 150, 3, 2, std::array<int, 3>{12000, 384, 24}, [](auto& r) {
    std::uniform_int_distribution<int> offset(-300, 300);
    return Index3{offset(r), offset(r), offset(r)};
  });
  const auto copy = nano_copy<float>(testing::openvdb_tree_from<openvdb::FloatTree>(recipe));
  ASSERT_NE(copy.tree, nullptr);
  const nano::TreeView<nanovdb::NanoTree<float>> view(*copy.tree);
  std::vector<Ray<double>> rays;
  for (int i = 0; i < 200; ++i) rays.push_back(testing::aimed_ray<double>(random, recipe, 3));
  testing::expect_threads_agree(view, rays);
}

// OpenVDB #1710 on NanoVDB: a semi-infinite ray (t1 = inf) over an empty grid ends at once
// with nothing; over a tiled grid (a root tile, an internal-node tile, one voxel) it gives
// the OpenVDB adapter's answers and the reference's for t1 = the largest finite T.
TEST(NanoVdbSameAnswers, SemiInfiniteRays) {
  const auto empty = nano_copy<float>(openvdb::FloatTree());
  ASSERT_NE(empty.tree, nullptr);
  const nano::TreeView<nanovdb::NanoTree<float>> empty_view(*empty.tree);
  Index3 lo{}, hi{};
  EXPECT_FALSE(empty_view.bounds(lo, hi));
  EXPECT_FALSE(empty_view.active_bounds(lo, hi));
  const Ray<float> ray{{0.5f, -3.25f, 7}, {0.25f, 1, -0.5f}, 0, std::numeric_limits<float>::infinity()};
  int visits = 0;
  const auto result = tree::for_each_node(empty_view, ray, Convention::cell, [&](const NodeVisit<float>&) {
    ++visits;
    return true;
  });
  EXPECT_EQ(result.error, RayError::none);
  EXPECT_EQ(visits, 0);
  EXPECT_FALSE(tree::first_active(empty_view, ray, Convention::node).has_value());

  openvdb::FloatTree tiled;
  tiled.addTile(3, openvdb::Coord(0, 0, 0), 1.0f, true);     // a root tile, voxels 0 .. 4095
  tiled.addTile(2, openvdb::Coord(-128, 0, 0), 1.0f, true);  // a 128^3 tile beside it
  tiled.setValueOn(openvdb::Coord(-300, 5, 9), 1.0f);        // and one voxel further out
  const auto copy = nano_copy<float>(tiled);
  ASSERT_NE(copy.tree, nullptr);
  Tally tally;
  for (Convention convention : {Convention::cell, Convention::node}) {
    check_ray(tiled, *copy.tree, Ray<float>{{-400.25f, 5.125f, 9.0625f}, {1, 0.0078125f, 0.00390625f}, 0, std::numeric_limits<float>::infinity()}, convention, true, tally);
    check_ray(tiled, *copy.tree, Ray<double>{{-400.25, 5.125, 9.0625}, {1, 0.0078125, 0.00390625}, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}, convention, true, tally);
  }
  EXPECT_GT(tally.active, 4096u);  // the root tile's voxels, expanded
  EXPECT_GT(tally.tiles, 0u);
}

}  // namespace
}  // namespace celldda
