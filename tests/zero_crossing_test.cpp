// first_zero_crossing (celldda/tree/zero_crossing.hpp, contract section 9) on a hand-made
// tree with values: the start value is read from the tile that holds the start voxel, at the
// tile's origin; the voxels of an active tile have the tile's value; a value of 0 has no sign
// and never crosses; `before` is the last active voxel with the start's sign.
#include <gtest/gtest.h>

#include "celldda/tree/zero_crossing.hpp"
#include "support/valued_set_tree.hpp"

namespace celldda::tree {
namespace {

// Level-0 blocks of 16 voxels: an active tile at the origin with value -1 (the inside), and
// beside it on x a leaf with voxel 16 active at +0 and voxel 17 active at +2; the background
// is +3. The ray runs along x from inside the tile, node convention: voxel i spans [i, i + 1).
testing::ValuedSetTree<3> tile_then_leaf() {
  testing::ValuedSetTree<3> tree({4, 2, 1}, 3.0f);
  EXPECT_TRUE(tree.add_tile(0, {0, 0, 0}));
  tree.set_value(0, {0, 0, 0}, -1.0f);
  tree.add_voxel({16, 5, 5});
  tree.set_value(3, {16, 5, 5}, 0.0f);
  tree.add_voxel({17, 5, 5});
  tree.set_value(3, {17, 5, 5}, 2.0f);
  return tree;
}

TEST(ZeroCrossing, FromInsideATileAcrossAZeroToThePositiveVoxel) {
  const testing::ValuedSetTree<3> tree = tile_then_leaf();
  const Ray<double> ray{{5.25, 5.25, 5.25}, {1, 0, 0}, 0, 30};
  const auto c = first_zero_crossing(tree, ray, Convention::node);
  EXPECT_EQ(c.error, RayError::none);
  EXPECT_EQ(c.start_ijk, (Index3{5, 5, 5}));
  EXPECT_EQ(c.t_start, 0);
  EXPECT_EQ(c.start_value, -1.0f);  // the tile's value, read at the tile's origin
  ASSERT_EQ(c.outcome, CrossingOutcome::found);
  EXPECT_EQ(c.crossing.entry.ijk, (Index3{17, 5, 5}));  // voxel 16's +0 does not cross
  EXPECT_EQ(c.crossing.entry.t_enter, 11.75);
  EXPECT_EQ(c.crossing.entry.t_exit, 12.75);
  EXPECT_EQ(c.crossing.value, 2.0f);
  ASSERT_TRUE(c.has_before);
  EXPECT_EQ(c.before.entry.ijk, (Index3{15, 5, 5}));  // the tile's last voxel on the ray
  EXPECT_EQ(c.before.entry.t_enter, 9.75);
  EXPECT_EQ(c.before.entry.t_exit, 10.75);
  EXPECT_EQ(c.before.value, -1.0f);
}

// The same tree from the leaf side, moving down x: the start voxel 17 is +2, voxel 16 (+0)
// is passed over, and the first voxel of the tile (15) crosses with the tile's value.
TEST(ZeroCrossing, FromTheLeafIntoTheTile) {
  const testing::ValuedSetTree<3> tree = tile_then_leaf();
  const Ray<double> ray{{17.5, 5.5, 5.5}, {-1, 0, 0}, 0, 30};
  const auto c = first_zero_crossing(tree, ray, Convention::node);
  EXPECT_EQ(c.start_ijk, (Index3{17, 5, 5}));
  EXPECT_EQ(c.start_value, 2.0f);
  ASSERT_EQ(c.outcome, CrossingOutcome::found);
  EXPECT_EQ(c.crossing.entry.ijk, (Index3{15, 5, 5}));
  EXPECT_EQ(c.crossing.entry.t_enter, 1.5);
  EXPECT_EQ(c.crossing.entry.t_exit, 2.5);
  EXPECT_EQ(c.crossing.value, -1.0f);
  ASSERT_TRUE(c.has_before);
  EXPECT_EQ(c.before.entry.ijk, (Index3{17, 5, 5}));
}

}  // namespace
}  // namespace celldda::tree
