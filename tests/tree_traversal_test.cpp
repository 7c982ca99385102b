// The hierarchical traversal's invariant (celldda/tree/tree_dda.hpp) on seeded random trees
// held in sets: every query equals, bit for bit, what the flat exact traversal of the same ray
// gives, filtered by the sets (active voxels, tiles, children): the active voxels (tiles
// expanded and whole), the first active voxel, the spans, the nodes visited at every level and
// every cell of the active voxels' box (for_each_cell).
// Trees with small blocks (so that rays cross many of them) and OpenVDB's sizes, near the
// origin and near both ends of int32; both conventions, both precisions; early stops;
// semi-infinite rays (OpenVDB #1710) over empty and tiled trees; rays on the faces of the
// bounds and of the active voxels' box; runs of consecutive children through block corners.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "celldda/tree/tree_queries.hpp"
#include "support/random_tree.hpp"
#include "support/set_tree.hpp"
#include "support/trace_list.hpp"

namespace celldda {
namespace {

using tree::ActiveEntry;
using tree::NodeState;
using tree::NodeVisit;
using tree::Span;
using tree::Tiles;

// Times compare as values: the exact time 0 has no sign, and the flat traversal's -0 or +0
// depends on which of the axes that cross at 0 it reads (the gate compares by value too).
// Every other time is one bit pattern.
template <class T>
bool same_time(T x, T y) {
  return x == y;
}

template <class T>
std::string describe(const NodeVisit<T>& v) {
  char text[160];
  std::snprintf(text, sizeof text, "%d %d %d %a %a level %u state %d", v.origin[0], v.origin[1],
                v.origin[2], double(v.t_enter), double(v.t_exit), v.level, int(v.state));
  return text;
}

template <class T>
std::string describe(const ActiveEntry<T>& e) {
  char text[160];
  std::snprintf(text, sizeof text, "%d %d %d %a %a level %u", e.ijk[0], e.ijk[1], e.ijk[2],
                double(e.t_enter), double(e.t_exit), e.level);
  return text;
}

template <class T>
std::vector<ActiveEntry<T>> tree_active(const testing::SetTree<3>& tree, const Ray<T>& ray,
                                        Convention convention, Tiles tiles) {
  std::vector<ActiveEntry<T>> list;
  const auto result = tree::for_each_active(tree, ray, convention, tiles, [&](const ActiveEntry<T>& e) {
    list.push_back(e);
    return true;
  });
  EXPECT_EQ(result.error, RayError::none);
  EXPECT_FALSE(result.stopped);
  return list;
}

// The flat exact level-0 list filtered by the sets: tiles expanded, or merged per tile.
template <class T>
std::vector<ActiveEntry<T>> reference_active(const testing::SetTree<3>& tree,
                                             const std::vector<Entry<T>>& flat, Tiles tiles) {
  std::vector<ActiveEntry<T>> list;
  Index3 last_tile{};
  int last_tile_level = -1;
  for (const Entry<T>& e : flat) {
    if (!tree.is_active(e.ijk)) {
      last_tile_level = -1;
      continue;
    }
    int tile_level = -1;
    for (int k = 0; k < 3 && tiles == Tiles::whole; ++k)
      if (tree.state(k, e.ijk) == NodeState::active && tree.reachable(k, e.ijk)) tile_level = k;
    if (tile_level < 0) {
      list.push_back({e.ijk, e.t_enter, e.t_exit, 0});
      last_tile_level = -1;
      continue;
    }
    const Index3 origin = tree.block(tile_level, e.ijk);
    if (tile_level == last_tile_level && origin == last_tile) {
      list.back().t_exit = e.t_exit;
    } else {
      list.push_back({origin, e.t_enter, e.t_exit, tree.block_log2(tile_level)});
    }
    last_tile = origin;
    last_tile_level = tile_level;
  }
  return list;
}

template <class T>
std::vector<Span<T>> reference_spans(const testing::SetTree<3>& tree, const std::vector<Entry<T>>& flat) {
  std::vector<Span<T>> spans;
  bool open = false;
  for (const Entry<T>& e : flat) {
    if (!tree.is_active(e.ijk)) {
      open = false;
    } else if (open) {
      spans.back().t_exit = e.t_exit;
    } else {
      spans.push_back({e.t_enter, e.t_exit});
      open = true;
    }
  }
  return spans;
}

template <class T>
void expect_same(const std::vector<ActiveEntry<T>>& got, const std::vector<ActiveEntry<T>>& want,
                 const std::string& what) {
  EXPECT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < std::min(got.size(), want.size()); ++i) {
    const bool same = got[i].ijk == want[i].ijk && same_time(got[i].t_enter, want[i].t_enter) &&
                      same_time(got[i].t_exit, want[i].t_exit) && got[i].level == want[i].level;
    ASSERT_TRUE(same) << what << "\nentry " << i << ": got " << describe(got[i]) << ", want "
                      << describe(want[i]);
  }
}

// Every query of one ray against the flat traversal over [t0, t1] (`flat_ray`: the same ray,
// or with a finite t1 past the tree for a semi-infinite one). Returns false, checking nothing,
// when the flat traversal rejects the ray for an end beyond int32 (near the ends of int32 a
// float origin rounds to multiples of 256 and may land outside), which the tree only clips.
// Active voxels and zero-length ones among them, over all rays checked: evidence that the
// rays meet the trees and their ties.
struct Tally {
  std::uint64_t active = 0;
  std::uint64_t zero_length = 0;
};
Tally tally;

template <class T>
bool check_ray(const testing::SetTree<3>& tree, const Ray<T>& ray, const Ray<T>& flat_ray,
               Convention convention) {
  const std::string what = std::string(convention == Convention::cell ? "cell " : "node ") +
                           (sizeof(T) == 4 ? "float " : "double ") + testing::ray_text(ray);
  const auto flat = testing::trace_list(flat_ray, {convention, 0});
  if (flat.result.error == RayError::index_out_of_range) return false;
  EXPECT_EQ(flat.result.error, RayError::none) << what;
  EXPECT_FALSE(flat.result.truncated) << what;

  const auto expanded = tree_active(tree, ray, convention, Tiles::expanded);
  tally.active += expanded.size();
  for (const auto& e : expanded) tally.zero_length += e.t_enter == e.t_exit;
  expect_same(expanded, reference_active(tree, flat.entries, Tiles::expanded), what + " expanded");
  expect_same(tree_active(tree, ray, convention, Tiles::whole),
              reference_active(tree, flat.entries, Tiles::whole), what + " whole");

  const std::optional<ActiveEntry<T>> first = tree::first_active(tree, ray, convention);
  EXPECT_EQ(first.has_value(), !expanded.empty()) << what;
  if (first && !expanded.empty()) expect_same<T>({*first}, {expanded.front()}, what + " first");

  std::vector<Span<T>> spans;
  tree::for_each_span(tree, ray, convention, [&](const Span<T>& s) {
    spans.push_back(s);
    return true;
  });
  const auto want_spans = reference_spans(tree, flat.entries);
  EXPECT_EQ(spans.size(), want_spans.size()) << what;
  for (std::size_t i = 0; i < std::min(spans.size(), want_spans.size()); ++i)
    EXPECT_TRUE(same_time(spans[i].t_enter, want_spans[i].t_enter) &&
                same_time(spans[i].t_exit, want_spans[i].t_exit))
        << what << " span " << i << ": got " << spans[i].t_enter << " " << spans[i].t_exit
        << ", want " << want_spans[i].t_enter << " " << want_spans[i].t_exit;

  // Cells: the flat traversal's entries in the active voxels' box, which the ray passes in one
  // run (each coordinate is monotone along it), entered and left at the box's faces.
  std::vector<Entry<T>> cells;
  tree::for_each_cell(tree, ray, convention, [&](const Entry<T>& e) {
    cells.push_back(e);
    return true;
  });
  std::vector<Entry<T>> want_cells;
  Index3 active_lo{}, active_hi{};
  if (tree.active_bounds(active_lo, active_hi))
    for (const Entry<T>& e : flat.entries) {
      bool in_box = true;
      for (int a = 0; a < 3; ++a) in_box = in_box && active_lo[a] <= e.ijk[a] && e.ijk[a] <= active_hi[a];
      if (in_box) want_cells.push_back(e);
    }
  EXPECT_EQ(cells.size(), want_cells.size()) << what << " cells";
  for (std::size_t i = 0; i < std::min(cells.size(), want_cells.size()); ++i) {
    const bool same = cells[i].ijk == want_cells[i].ijk && same_time(cells[i].t_enter, want_cells[i].t_enter) &&
                      same_time(cells[i].t_exit, want_cells[i].t_exit);
    EXPECT_TRUE(same) << what << " cell " << i << ": got " << testing::to_text<T>({cells[i]}) << "want "
                      << testing::to_text<T>({want_cells[i]});
    if (!same) break;  // the rest would repeat it
  }

  // Nodes: per level, the flat traversal at that level's block size, where the walk reaches
  // (the parent is a child; at the top, inside the bounds).
  std::array<std::vector<NodeVisit<T>>, 3> visits;
  tree::for_each_node(tree, ray, convention, [&](const NodeVisit<T>& v) {
    for (int k = 0; k < 3; ++k)
      if (tree.block_log2(k) == v.level) visits[k].push_back(v);
    return true;
  });
  Index3 lo{}, hi{};
  const bool any = tree.bounds(lo, hi);
  for (int k = 0; k < 3; ++k) {
    const auto level_list = testing::trace_list(flat_ray, {convention, tree.block_log2(k)});
    std::vector<NodeVisit<T>> want;
    for (const Entry<T>& e : level_list.entries) {
      bool in_bounds = any;
      for (int a = 0; a < 3; ++a) in_bounds = in_bounds && lo[a] <= e.ijk[a] && e.ijk[a] <= hi[a];
      if (in_bounds && tree.reachable(k, e.ijk))
        want.push_back({e.ijk, e.t_enter, e.t_exit, tree.block_log2(k), tree.state(k, e.ijk)});
    }
    EXPECT_EQ(visits[k].size(), want.size()) << what << " level " << k;
    for (std::size_t i = 0; i < std::min(want.size(), visits[k].size()); ++i)
      EXPECT_TRUE(visits[k][i].origin == want[i].origin && visits[k][i].state == want[i].state &&
                  same_time(visits[k][i].t_enter, want[i].t_enter) &&
                  same_time(visits[k][i].t_exit, want[i].t_exit))
          << what << " level " << k << " node " << i << ": got " << describe(visits[k][i])
          << ", want " << describe(want[i]);
  }

  // Early stop: the first two active entries, then nothing more.
  std::vector<ActiveEntry<T>> two;
  const auto stopped = tree::for_each_active(tree, ray, convention, Tiles::expanded, [&](const ActiveEntry<T>& e) {
    two.push_back(e);
    return two.size() < 2;
  });
  EXPECT_EQ(stopped.stopped, expanded.size() >= 2) << what;
  expect_same(two, std::vector<ActiveEntry<T>>(expanded.begin(), expanded.begin() + std::min<std::size_t>(2, expanded.size())), what + " stop");
  return true;
}

testing::SetTree<3> build(const std::array<unsigned, 3>& log2, const testing::TreeRecipe& recipe) {
  testing::SetTree<3> tree(log2);
  for (const Index3& v : recipe.voxels) tree.add_voxel(v);
  for (const auto& [k, v] : recipe.tiles) tree.add_tile(k, v);
  return tree;
}

// A ray given in node coordinates, moved to `convention`'s (the cell convention's are h lower).
Ray<double> in_convention(Ray<double> ray, Convention convention) {
  for (double& x : ray.origin) x -= index_offset(convention);
  return ray;
}

// check_ray on the ray and on its float copy (every value here is exact in float).
void check_in_both_precisions(const testing::SetTree<3>& tree, const Ray<double>& ray,
                              Convention convention) {
  EXPECT_TRUE(check_ray(tree, ray, ray, convention));
  const Ray<float> ray_f{{float(ray.origin[0]), float(ray.origin[1]), float(ray.origin[2])},
                         {float(ray.direction[0]), float(ray.direction[1]), float(ray.direction[2])},
                         float(ray.t0), float(ray.t1)};
  EXPECT_TRUE(check_ray(tree, ray_f, ray_f, convention));
}

struct Config {
  const char* name;
  std::array<unsigned, 3> log2;
  std::array<int, 3> tile_radius;
  std::int64_t base;  // the clusters' centres are near (base, base, base)
};

// gtest prints a parameter without a printer as its bytes, the name's pointer among them: test
// names (which ctest lists) would change from one build to the next.
void PrintTo(const Config& config, std::ostream* out) { *out << config.name; }

class TreeTraversal : public ::testing::TestWithParam<Config> {};

TEST_P(TreeTraversal, EveryQueryIsTheFlatTraversalFiltered) {
  const Config& config = GetParam();
  const std::uint64_t seed = 20261216;
  std::printf("seed %llu, tree %s\n", static_cast<unsigned long long>(seed), config.name);
  std::mt19937_64 random(seed);
  const int top = 1 << config.log2[0];
  int checked = 0, skipped = 0;
  tally = {};
  for (int trial = 0; trial < 12; ++trial) {
    const auto recipe = testing::random_tree<3>(random, 3, 150, 3, 3, config.tile_radius, [&](auto& r) {
      std::uniform_int_distribution<int> offset(-2 * top, 2 * top);
      Index3 c{};
      for (int a = 0; a < 3; ++a) c[a] = static_cast<std::int32_t>(config.base + offset(r));
      return c;
    });
    const testing::SetTree<3> tree = build(config.log2, recipe);
    for (int i = 0; i < 40; ++i) {
      for (Convention convention : {Convention::cell, Convention::node}) {
        const auto ray_d = testing::aimed_ray<double>(random, recipe, 3);
        (check_ray(tree, ray_d, ray_d, convention) ? checked : skipped) += 1;
        const auto ray_f = testing::aimed_ray<float>(random, recipe, 3);
        (check_ray(tree, ray_f, ray_f, convention) ? checked : skipped) += 1;
        if (HasFailure()) return;
      }
    }
  }
  std::printf("%d rays checked, %d beyond int32 for the flat traversal; %llu active voxels met, "
              "%llu of them zero-length\n", checked, skipped,
              static_cast<unsigned long long>(tally.active),
              static_cast<unsigned long long>(tally.zero_length));
  EXPECT_GT(checked, 3 * skipped);
  EXPECT_GT(tally.active, static_cast<unsigned>(checked));
  EXPECT_GT(tally.zero_length, 0u);
}

constexpr std::int64_t int32_top = std::numeric_limits<std::int32_t>::max();
constexpr std::int64_t int32_bottom = std::numeric_limits<std::int32_t>::min();

INSTANTIATE_TEST_SUITE_P(
    Trees, TreeTraversal,
    ::testing::Values(Config{"small_blocks_4_2_1", {4, 2, 1}, {12, 6, 3}, 0},
                      Config{"openvdb_sizes_12_7_3", {12, 7, 3}, {40, 20, 8}, -100},
                      Config{"near_int32_top", {4, 2, 1}, {12, 6, 3}, int32_top - 200},
                      Config{"near_int32_bottom", {5, 3, 1}, {12, 6, 3}, int32_bottom + 200}),
    [](const auto& test) { return std::string(test.param.name); });

// Runs of consecutive children, where a stopped finer iterator goes on into the next entry
// instead of restarting, broken by inactive leaves, where it restarts; rays from lattice
// points with integer directions, so they pass through block edges and corners exactly and the
// lists at every level have ties and zero-length entries at the blocks' ends. Every voxel of
// 0 .. 15 on each axis is active but for the 2-blocks whose index sum is a multiple of 5.
TEST(TreeTraversalRuns, ConsecutiveChildrenThroughBlockCornersAreTheFlatTraversalFiltered) {
  testing::SetTree<3> tree({4, 2, 1});
  for (int x = 0; x < 16; ++x)
    for (int y = 0; y < 16; ++y)
      for (int z = 0; z < 16; ++z)
        if ((x / 2 + y / 2 + z / 2) % 5 != 0) tree.add_voxel({x, y, z});
  const std::array<std::array<double, 3>, 8> directions{{
      {1, 1, 0}, {1, 1, 1}, {2, 1, 0}, {1, -1, 1}, {-1, -2, 1}, {3, 1, 2}, {-2, 2, -1}, {1, 0, 0}}};
  const std::array<std::array<double, 3>, 4> origins{{{0, 0, 0}, {8, 8, 8}, {4, 12, 2}, {16, 0, 8}}};
  tally = {};
  for (Convention convention : {Convention::cell, Convention::node}) {
    for (const auto& d : directions)
      for (const auto& o : origins) {
        // Back from o to outside the tree, then across it: the clip starts on a lattice point.
        check_in_both_precisions(
            tree, in_convention({{o[0] - 20 * d[0], o[1] - 20 * d[1], o[2] - 20 * d[2]}, d, 0, 40}, convention),
            convention);
        if (HasFailure()) return;
      }
  }
  EXPECT_GT(tally.active, 1000u);
  EXPECT_GT(tally.zero_length, 0u);
}

// OpenVDB #1710: a semi-infinite ray over an empty tree ends at once, with nothing.
TEST(TreeTraversalSemiInfinite, EmptyTreeEndsAtOnce) {
  const testing::SetTree<3> empty({12, 7, 3});
  const Ray<float> ray{{0.5f, 0.25f, -3}, {1, 0.5f, 0.25f}, 0, std::numeric_limits<float>::infinity()};
  int calls = 0;
  const auto result = tree::for_each_node(empty, ray, Convention::node, [&](const NodeVisit<float>&) {
    ++calls;
    return true;
  });
  EXPECT_EQ(result.error, RayError::none);
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(tree::first_active(empty, ray, Convention::cell).has_value());
}

// The same over a tree of one top-level active tile and a leaf beside it: the answers are the
// flat traversal's up to a finite t1 past the tree (where nothing more is active).
TEST(TreeTraversalSemiInfinite, TiledTreeIsTheFlatTraversalUpToPastTheTree) {
  testing::SetTree<3> tiled({5, 3, 1});
  tiled.add_tile(0, {40, 0, 0});
  tiled.add_voxel({-3, 1, 2});
  tiled.add_tile(2, {-7, 1, 2});
  for (Convention convention : {Convention::cell, Convention::node}) {
    const Ray<double> ray{{-20.25, 1.25, 2.25}, {1, 0.001, -0.001}, 0, std::numeric_limits<double>::infinity()};
    Ray<double> finite = ray;
    finite.t1 = 200;  // past x = 64, the tile's far face; y, z stay in voxels 1 and 2
    EXPECT_TRUE(check_ray(tiled, ray, finite, convention));
    const Ray<float> ray_f{{-20.25f, 1.25f, 2.25f}, {1, 0.001f, -0.001f}, 0, std::numeric_limits<float>::infinity()};
    Ray<float> finite_f = ray_f;
    finite_f.t1 = 200;
    EXPECT_TRUE(check_ray(tiled, ray_f, finite_f, convention));
  }
}

// A direction so small that the ray leaves the tree's bounds only after T's largest finite
// time: t1 = +inf is the largest finite T (tree_dda.hpp), so the answers are the flat
// traversal's up to that time, not up to the exact instant of the far face (past the range of
// T). One top-level tile fills x in [0, 32); with d_x = 2^-124 (float) or 2^-1020 (double) the
// boundary x = 16 is crossed at 2^128 or 2^1024, just past the largest finite T.
TEST(TreeTraversalSemiInfinite, TinyDirectionLeavesTheTreeAfterTheLargestTime) {
  testing::SetTree<3> tree({5, 3, 1});
  ASSERT_TRUE(tree.add_tile(0, {0, 0, 0}));
  for (Convention convention : {Convention::cell, Convention::node}) {
    const Ray<float> ray_f{{0.25f, 1.25f, 2.25f}, {0x1p-124f, 0, 0}, 0,
                           std::numeric_limits<float>::infinity()};
    Ray<float> finite_f = ray_f;
    finite_f.t1 = std::numeric_limits<float>::max();
    EXPECT_TRUE(check_ray(tree, ray_f, finite_f, convention));
    const Ray<double> ray{{0.25, 1.25, 2.25}, {0x1p-1020, 0, 0}, 0,
                          std::numeric_limits<double>::infinity()};
    Ray<double> finite = ray;
    finite.t1 = std::numeric_limits<double>::max();
    EXPECT_TRUE(check_ray(tree, ray, finite, convention));
  }
}

// Rays that start, end or touch on the faces of the tree's bounds, or pass beside them on an
// axis they do not move along: the clip's closed and open ends, against the flat traversal.
// One top-level tile fills the bounds, voxels 0 .. 15: the box [-h, 16 - h) on every axis.
TEST(TreeTraversalClip, RaysOnTheBoundsFacesAreTheFlatTraversalFiltered) {
  testing::SetTree<3> tree({4, 2, 1});
  ASSERT_TRUE(tree.add_tile(0, {0, 0, 0}));
  struct Case {
    const char* what;
    std::array<double, 3> o, d;  // node coordinates: the cell convention's are h lower
    double t0, t1;
  };
  const Case cases[] = {
      {"beside, not moving on y", {0.5, 20, 0.5}, {1, 0, 0}, 0, 10},
      {"on the upper face, not moving on y", {0.5, 16, 0.5}, {1, 0, 0}, 0, 10},
      {"on the lower face, not moving on y", {0.5, 0, 0.5}, {1, 0, 0}, 0, 10},
      {"starts on the lower face", {-1, 0.5, 0.5}, {1, 0, 0}, 1, 5},
      {"ends on the upper face", {0.5, 0.5, 0.5}, {1, 0, 0}, 0, 15.5},
      {"ends on the lower face, moving down", {5.5, 0.5, 0.5}, {-1, 0, 0}, 0, 5.5},
      {"touches the lower face", {-1, 0.5, 0.5}, {1, 0, 0}, 0, 1},
      {"touches the upper face", {17, 0.5, 0.5}, {-1, 0, 0}, 0, 1},
      {"starts on the upper face, moving in", {16, 0.5, 0.5}, {-1, 0, 0}, 0, 3},
      {"starts on the upper face, moving out", {16, 0.5, 0.5}, {1, 0, 0}, 0, 3},
      {"touches the lower corner", {-1, -1, 0.5}, {1, 1, 0}, 0, 1},
      {"touches the upper corner", {17, 17, 0.5}, {-1, -1, 0}, 0, 1},
  };
  for (Convention convention : {Convention::cell, Convention::node}) {
    for (const Case& c : cases) {
      SCOPED_TRACE(c.what);
      check_in_both_precisions(tree, in_convention({c.o, c.d, c.t0, c.t1}, convention), convention);
    }
  }
}

// The same on the faces of the active voxels' box, where it lies strictly inside the tree's
// bounds: the queries of active entries clip to that box (Clip::active_bounds). Active voxels
// 5 .. 9 on x at y = 6, z = 7, in the bounds 0 .. 15: the box [5 - h, 10 - h) x [6 - h, 7 - h)
// x [7 - h, 8 - h). A ray through the box's lower x-y edge moving down on y is in voxel
// (5, 6, 7) for one instant: a zero-length entry, which the clip keeps (a closed start and end).
TEST(TreeTraversalClip, RaysOnTheActiveBoxFacesAreTheFlatTraversalFiltered) {
  testing::SetTree<3> tree({4, 2, 1});
  for (int x = 5; x <= 9; ++x) tree.add_voxel({x, 6, 7});
  Index3 lo{}, hi{};
  ASSERT_TRUE(tree.active_bounds(lo, hi));
  ASSERT_EQ(lo, (Index3{5, 6, 7}));
  ASSERT_EQ(hi, (Index3{9, 6, 7}));
  struct Case {
    const char* what;
    std::array<double, 3> o, d;  // node coordinates: the cell convention's are h lower
    double t0, t1;
    std::size_t active;  // the active entries the flat list has (zero-length ones included)
  };
  const Case cases[] = {
      {"along x on the lower y face", {-1, 6, 7.5}, {1, 0, 0}, 0, 20, 5},
      {"along x on the upper y face", {-1, 7, 7.5}, {1, 0, 0}, 0, 20, 0},
      {"starts on the lower x face, ends on voxel 7's", {5, 6.5, 7.5}, {1, 0, 0}, 0, 2, 3},
      {"ends on the lower x face", {2, 6.5, 7.5}, {1, 0, 0}, 0, 3, 1},
      {"ends on the upper x face, moving down", {12, 6.5, 7.5}, {-1, 0, 0}, 0, 2, 0},
      {"starts on the upper x face, moving down", {10, 6.5, 7.5}, {-1, 0, 0}, 0, 1, 1},
      {"grazes the lower x-y edge, moving down on y", {4, 7, 7.5}, {1, -1, 0}, 0, 2, 1},
      {"grazes the upper x-y edge", {11, 6, 7.5}, {-1, 1, 0}, 0, 2, 0},
      {"through the lower corner", {4, 5, 6}, {1, 1, 1}, 0, 2, 1},
  };
  for (Convention convention : {Convention::cell, Convention::node}) {
    for (const Case& c : cases) {
      SCOPED_TRACE(c.what);
      const Ray<double> ray = in_convention({c.o, c.d, c.t0, c.t1}, convention);
      check_in_both_precisions(tree, ray, convention);
      EXPECT_EQ(tree_active(tree, ray, convention, Tiles::expanded).size(), c.active);
    }
  }
}

// What the active voxels' box saves: one active voxel, 5 6 7, in a tree of 16-, 4- and 2-voxel
// blocks, and a ray along x across the whole tree. Clipped to the tree's bounds (x in 0 .. 15)
// the walk visits 1 block of 16, the 4 blocks of 4 in that child and the 2 blocks of 2 in the
// child 4 4 4: 7; clipped to the active box (x = 5) it visits the one block of each level that
// holds the voxel: 3. Both report the same active voxel with the same times.
TEST(TreeTraversalClip, TheActiveBoxSkipsTheBlocksOutsideIt) {
  testing::SetTree<3> tree({4, 2, 1});
  tree.add_voxel({5, 6, 7});
  struct Count {
    int nodes = 0;
    std::vector<ActiveEntry<double>> entries;
    bool node(const NodeVisit<double>&) { return ++nodes, true; }
    bool active(const ActiveEntry<double>& e) { return entries.push_back(e), true; }
    bool gap() { return true; }
  };
  const Ray<double> ray{{-100, 6.5, 7.5}, {1, 0, 0}, 0, 200};
  Count bounded, active_only;
  tree::TreeDDA<double, testing::SetTree<3>> whole(tree, ray, Convention::node, Tiles::expanded,
                                                   tree::Clip::tree_bounds);
  tree::TreeDDA<double, testing::SetTree<3>> cut(tree, ray, Convention::node, Tiles::expanded,
                                                 tree::Clip::active_bounds);
  EXPECT_TRUE(whole.run(bounded));
  EXPECT_TRUE(cut.run(active_only));
  EXPECT_EQ(bounded.nodes, 7);
  EXPECT_EQ(active_only.nodes, 3);
  expect_same(active_only.entries, bounded.entries, "active box against tree bounds");
  ASSERT_EQ(bounded.entries.size(), 1u);
  EXPECT_EQ(bounded.entries[0].t_enter, 105);
  EXPECT_EQ(bounded.entries[0].t_exit, 106);
}

// Rays that start within a rounding of the far face they leave by: t0 = RN(t*), t* the exact
// instant at which the ray leaves the tree's bounds, so the clip decides t0 against t* by the
// exact tie test (their rounded times are equal). Below t* the clipped ray is one zero-length
// entry in the last voxel; above it, nothing. The origins are chosen so that n = face - o is
// exact; fma(3, t0, -n) = 3 t0 - n rounded once has the exact sign, so the test knows which
// side each case is on, and asserts that both occur.
TEST(TreeTraversalClip, StartsWithinARoundingOfTheFarFace) {
  testing::SetTree<3> tree({4, 2, 1});
  ASSERT_TRUE(tree.add_tile(0, {0, 0, 0}));
  int inside = 0, outside = 0;
  for (Convention convention : {Convention::cell, Convention::node}) {
    const double h = convention == Convention::cell ? 0.5 : 0;
    const double face = 16 - h;  // the upper face of voxel 15
    for (int k = 1; k <= 24; ++k) {
      const double o = 0.25 + k * 0x1p-20 - h;  // 16 - h - o is exact in float and double
      const double n = face - o;
      const double t0 = n / 3;
      const Ray<double> ray{{o, 0.5 - h, 0.5 - h}, {3, 0, 0}, t0, t0 + 1};
      (std::fma(3, t0, -n) < 0 ? inside : outside) += 1;
      EXPECT_TRUE(check_ray(tree, ray, ray, convention));
      const float t0_f = static_cast<float>(n) / 3;
      const Ray<float> ray_f{{float(o), float(0.5 - h), float(0.5 - h)}, {3, 0, 0}, t0_f, t0_f + 1};
      (std::fma(3, double(t0_f), -n) < 0 ? inside : outside) += 1;
      EXPECT_TRUE(check_ray(tree, ray_f, ray_f, convention));
    }
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0);
}

// Rays that enter the tree's bounds through a corner's two faces at instants whose rounded
// times are equal but which differ exactly, x moving down: the clip orders the two crossings by
// the exact tie test, whose cross-multiplication must keep sign(d_x d_y). The tile fills x in
// [-16, 0), y in [0, 16); the ray enters through the upper x face at t_x = n_x / 3 (d_x = -3)
// and the lower y face at t_y = n_y / 7, n_y = fl(fl(7 n_x) / 3) so that the two nearly agree.
// n_x is a multiple of 2^-51 in [1, 1.25), so the origins are exact, and 7 n_x - 3 n_y is
// computed exactly (each product's error by fma, the rounded products' difference exact by
// Sterbenz, the errors multiples of 2^-51 of at most that size), so the test knows which
// crossing is later, and asserts that both orders occur among the cases whose rounded times tie.
TEST(TreeTraversalClip, CornerEntriesWhoseRoundedTimesTie) {
  testing::SetTree<3> tree({4, 2, 1});
  ASSERT_TRUE(tree.add_tile(0, {-16, 0, 0}));
  int x_later = 0, y_later = 0;
  for (Convention convention : {Convention::cell, Convention::node}) {
    const double h = convention == Convention::cell ? 0.5 : 0;
    for (std::int64_t k = 1; k <= 4000; ++k) {
      const double n_x = 1 + static_cast<double>(k * 2654435761 % (std::int64_t{1} << 49)) * 0x1p-51;
      const double n_y = 7 * n_x / 3;
      if (n_x / 3 != n_y / 7) continue;  // the rounded times must tie
      const double a = 7 * n_x, b = 3 * n_y;
      const double exact = (a - b) + (std::fma(7, n_x, -a) - std::fma(3, n_y, -b));
      if (exact == 0) continue;
      (exact > 0 ? x_later : y_later) += 1;
      const Ray<double> ray{{-h + n_x, -h - n_y, 0.5 - h}, {-3, 7, 0}, 0, 4};
      EXPECT_TRUE(check_ray(tree, ray, ray, convention));
    }
  }
  EXPECT_GT(x_later, 0);
  EXPECT_GT(y_later, 0);
}

// The reason first_active gives for rejecting `ray` (none when it traces it, finding nothing).
RayError rejection_of(const testing::SetTree<3>& tree, const Ray<double>& ray) {
  RayError error = RayError::none;
  EXPECT_FALSE(tree::first_active(tree, ray, Convention::cell, &error).has_value());
  return error;
}

// Rejections: the reasons of validate(), with infinite t allowed.
TEST(TreeTraversalRejects, InvalidRays) {
  testing::SetTree<3> tree({4, 2, 1});
  tree.add_voxel({0, 0, 0});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto error_of = [&](const Ray<double>& ray) { return rejection_of(tree, ray); };
  EXPECT_EQ(error_of({{nan, 0, 0}, {1, 0, 0}, 0, 1}), RayError::non_finite);
  EXPECT_EQ(error_of({{0, 0, 0}, {1, 0, 0}, nan, 1}), RayError::non_finite);
  EXPECT_EQ(error_of({{0, 0, 0}, {1, 0, 0}, 0, nan}), RayError::non_finite);
  EXPECT_EQ(error_of({{0, 0, 0}, {0, 0, 0}, 0, 1}), RayError::zero_direction);
  EXPECT_EQ(error_of({{0, 0, 0}, {1, 0, 0}, 2, 1}), RayError::reversed_range);
  EXPECT_EQ(error_of({{-5, 0, 0}, {1, 0, 0}, -std::numeric_limits<double>::infinity(), 0}), RayError::none);
}

// Only t0 = -inf and t1 = +inf are allowed (contract section 9): a range that starts at +inf or
// ends at -inf names no finite part of the ray and is refused as non-finite, not walked as an
// empty range (found by a black-box check: the point at t = +-DBL_MAX of o = (3, 3, 3),
// d = (2^-1074, 0, 0) lies in the active voxel (3, 3, 3), yet `celldda trace --grid` printed no
// entry for t0 = t1 = inf or t0 = t1 = -inf).
TEST(TreeTraversalRejects, RangesThatStartAtPlusInfinityOrEndAtMinusInfinity) {
  testing::SetTree<3> tree({4, 2, 1});
  tree.add_voxel({3, 3, 3});
  const double inf = std::numeric_limits<double>::infinity();
  const auto error_of = [&](const Ray<double>& ray) { return rejection_of(tree, ray); };
  EXPECT_EQ(error_of({{3, 3, 3}, {0x1p-1074, 0, 0}, inf, inf}), RayError::non_finite);
  EXPECT_EQ(error_of({{3, 3, 3}, {0x1p-1074, 0, 0}, -inf, -inf}), RayError::non_finite);
  EXPECT_EQ(error_of({{3, 3, 3}, {1, 0, 0}, inf, inf}), RayError::non_finite);
  EXPECT_EQ(error_of({{-5, 3, 3}, {1, 0, 0}, 0, -inf}), RayError::non_finite);
  // The finite stand-ins are walked: the point at +-DBL_MAX is in the active voxel.
  const double largest = std::numeric_limits<double>::max();
  RayError error = RayError::none;
  EXPECT_TRUE(tree::first_active(tree, Ray<double>{{3, 3, 3}, {0x1p-1074, 0, 0}, largest, largest},
                                 Convention::cell, &error).has_value());
  EXPECT_EQ(error, RayError::none);
}

}  // namespace
}  // namespace celldda
