// Every tree query stops where its sink says, at every kind of event the walk passes: a span
// closed by an inactive voxel inside a leaf, by an inactive block above the voxels or by the
// end, a whole active tile, a node visit. The query reports the stop and nothing after it.
#include <gtest/gtest.h>

#include <vector>

#include "celldda/tree/tree_queries.hpp"
#include "support/set_tree.hpp"

namespace celldda {
namespace {

using tree::ActiveEntry;
using tree::NodeVisit;
using tree::Span;
using tree::Tiles;

// Blocks of edge 16, 4 and 2 (node convention: voxel i spans [i, i + 1)). Along y = z = 0.5:
// voxels 0 and 3 active (leaves [0, 2) and [2, 4)), nothing in [4, 16), then two top-level
// active tiles [16, 32) and [32, 48).
testing::SetTree<3> stepping_tree() {
  testing::SetTree<3> tree({4, 2, 1});
  tree.add_voxel({0, 0, 0});
  tree.add_voxel({3, 0, 0});
  EXPECT_TRUE(tree.add_tile(0, {16, 0, 0}));
  EXPECT_TRUE(tree.add_tile(0, {32, 0, 0}));
  return tree;
}

Ray<double> along_x(double x0) { return {{x0, 0.5, 0.5}, {1, 0, 0}, 0, 60}; }

std::vector<Span<double>> spans(const testing::SetTree<3>& tree, const Ray<double>& ray,
                                std::size_t stop_after, bool& stopped) {
  std::vector<Span<double>> list;
  const auto result = tree::for_each_span(tree, ray, Convention::node, [&](const Span<double>& s) {
    list.push_back(s);
    return list.size() < stop_after;
  });
  EXPECT_EQ(result.error, RayError::none);
  stopped = result.stopped;
  return list;
}

// From x = 0.5 the first span, voxel 0's [0, 0.5], is closed by voxel 1, inactive in the same
// leaf; from x = 3.5 the first span, voxel 3's, by the inactive block [4, 8) one level up.
TEST(TreeEarlyStop, SpanSinkStopsAtTheGapThatClosesTheSpan) {
  const testing::SetTree<3> tree = stepping_tree();
  for (double x0 : {0.5, 3.5}) {
    bool stopped = false;
    const auto all = spans(tree, along_x(x0), 100, stopped);
    EXPECT_FALSE(stopped);
    ASSERT_GE(all.size(), 2u) << x0;
    const auto first = spans(tree, along_x(x0), 1, stopped);
    EXPECT_TRUE(stopped) << x0;
    ASSERT_EQ(first.size(), 1u) << x0;
    EXPECT_EQ(first[0].t_enter, 0) << x0;
    EXPECT_EQ(first[0].t_exit, 0.5) << x0;
  }
}

// From x = 16.5 the one span, the two tiles' [0, 31.5], is closed by the end of the walk; a
// sink that stops there is reported as stopped too.
TEST(TreeEarlyStop, SpanSinkStopsAtTheSpanTheEndCloses) {
  const testing::SetTree<3> tree = stepping_tree();
  bool stopped = false;
  const auto all = spans(tree, along_x(16.5), 100, stopped);
  EXPECT_FALSE(stopped);
  const auto first = spans(tree, along_x(16.5), 1, stopped);
  EXPECT_TRUE(stopped);
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].t_enter, 0);
  EXPECT_EQ(first[0].t_exit, 31.5);
}

// From x = 16.5, with tiles whole, the first entry is the tile [16, 32) (t in [0, 15.5]); a
// sink that stops there never sees the tile [32, 48).
TEST(TreeEarlyStop, ActiveSinkStopsAtAWholeTile) {
  const testing::SetTree<3> tree = stepping_tree();
  std::vector<ActiveEntry<double>> seen;
  const auto result = tree::for_each_active(tree, along_x(16.5), Convention::node, Tiles::whole,
                                            [&](const ActiveEntry<double>& e) {
                                              seen.push_back(e);
                                              return false;
                                            });
  EXPECT_TRUE(result.stopped);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].ijk, (Index3{16, 0, 0}));
  EXPECT_EQ(seen[0].level, 4u);
  EXPECT_EQ(seen[0].t_enter, 0);
  EXPECT_EQ(seen[0].t_exit, 15.5);
}

// A node sink that stops at the first visit, the top-level block [0, 16), gets nothing else.
TEST(TreeEarlyStop, NodeSinkStopsAtTheFirstVisit) {
  const testing::SetTree<3> tree = stepping_tree();
  std::vector<NodeVisit<double>> all, first;
  const auto whole = tree::for_each_node(tree, along_x(0.5), Convention::node, [&](const NodeVisit<double>& v) {
    all.push_back(v);
    return true;
  });
  EXPECT_FALSE(whole.stopped);
  ASSERT_GE(all.size(), 2u);
  const auto result = tree::for_each_node(tree, along_x(0.5), Convention::node, [&](const NodeVisit<double>& v) {
    first.push_back(v);
    return false;
  });
  EXPECT_TRUE(result.stopped);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].origin, (Index3{0, 0, 0}));
  EXPECT_EQ(first[0].level, 4u);
  EXPECT_EQ(first[0].state, tree::NodeState::child);
}

}  // namespace
}  // namespace celldda
