// Exact instants (celldda/tree/instant.hpp) on hand-worked rays: the index at a crossing
// instant with the contract's floor on tied axes, the limits just after and before it, exact
// order of instants whose rounded times are equal, and rounding that matches exact mode's; the
// index where the rounded guess is far off or out of reach, or where floor(x + h) rounds across
// a face of an exact coordinate, comparisons with values, and the transition between blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "celldda/exact_dda.hpp"
#include "celldda/tree/instant.hpp"

namespace celldda::tree {
namespace {

// Node convention, o = (0.5, 0.5, 0.5), d = (1, -1, 0): at t* = 1/2 axis 0 reaches x = 1 and
// axis 1 reaches y = 0 together (contract section 3's zero-length example).
const Ray<double> tie_ray{{0.5, 0.5, 0.5}, {1, -1, 0}, 0, 1};

TEST(Instant, TiedAxesFollowTheFloorAtTheInstantAndMoveAfterIt) {
  const Line line = Line::of(tie_ray, Convention::node);
  exact::PathCounts counts;
  const Instant x_reaches_1{0, 1.0};
  // At the instant: x = 1 is in node 1, y = 0 in node 0 (floor), z stays in node 0.
  EXPECT_EQ(voxel_at(line, x_reaches_1, Side::at, counts), (std::array<std::int64_t, 3>{1, 0, 0}));
  // Just after: y < 0 is in node -1. Just before: x < 1 is in node 0, y > 0 in node 0.
  EXPECT_EQ(voxel_at(line, x_reaches_1, Side::after, counts), (std::array<std::int64_t, 3>{1, -1, 0}));
  EXPECT_EQ(voxel_at(line, x_reaches_1, Side::before, counts), (std::array<std::int64_t, 3>{0, 0, 0}));
  // Reached through axis 1 instead, the same instant gives the same voxels.
  const Instant y_reaches_0{1, 0.0};
  EXPECT_EQ(compare(line, x_reaches_1, y_reaches_0, counts), 0);
  EXPECT_EQ(voxel_at(line, y_reaches_0, Side::at, counts), (std::array<std::int64_t, 3>{1, 0, 0}));
  EXPECT_EQ(voxel_at(line, y_reaches_0, Side::after, counts), (std::array<std::int64_t, 3>{1, -1, 0}));
}

TEST(Instant, CellConventionShiftsFacesByAHalf) {
  const Line line = Line::of(tie_ray, Convention::cell);
  exact::PathCounts counts;
  // Cell faces are at k - 1/2: x = 1.5 at t* = 1, where y = -0.5 is the face of cells -1 | 0.
  const Instant x_reaches{0, 1.5};
  EXPECT_EQ(voxel_at(line, x_reaches, Side::at, counts), (std::array<std::int64_t, 3>{2, 0, 1}));
  EXPECT_EQ(voxel_at(line, x_reaches, Side::after, counts), (std::array<std::int64_t, 3>{2, -1, 1}));
  EXPECT_EQ(voxel_at(line, x_reaches, Side::before, counts), (std::array<std::int64_t, 3>{1, 0, 1}));
}

// Two crossings 2^-60 apart in time: their rounded times are equal, the exact order is not.
TEST(Instant, NearTiesAreOrderedExactly) {
  const Ray<double> ray{{0, 0x1p-60, 0}, {1, 1, 1}, 0, 4};
  const Line line = Line::of(ray, Convention::node);
  exact::PathCounts counts;
  const Instant x{0, 1.0}, y{1, 1.0};  // t = 1 and t = 1 - 2^-60, which rounds to 1
  EXPECT_EQ(round_instant<double>(line, y, counts), 1.0);
  EXPECT_EQ(compare(line, x, y, counts), 1);
  EXPECT_EQ(compare(line, y, x, counts), -1);
  EXPECT_EQ(compare(line, y, Instant{-1, 1.0}, counts), -1);
  // At x's crossing (t = 1) y is already past 1 and z is on 1: the voxel is (1, 1, 1); at y's,
  // x and z are still below 1.
  EXPECT_EQ(voxel_at(line, x, Side::at, counts), (std::array<std::int64_t, 3>{1, 1, 1}));
  EXPECT_EQ(voxel_at(line, y, Side::at, counts), (std::array<std::int64_t, 3>{0, 1, 0}));
  EXPECT_GT(counts.location_fallbacks, 0u);  // 2^-60 is inside every filter's slack
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(compare(line, Instant{-1, -inf}, x, counts), -1);
  EXPECT_EQ(compare(line, Instant{-1, inf}, x, counts), 1);
}

// A crossing's rounded time is the one exact mode reports for it.
TEST(Instant, RoundingIsExactModes) {
  const Ray<float> ray{{0.1f, 0.3f, -0.7f}, {0.37f, -1.3f, 0.011f}, 0, 20};
  const Line line = Line::of(ray, Convention::cell);
  ExactCrossings<float> crossings(ray);
  exact::PathCounts counts;
  for (int a = 0; a < 3; ++a)
    for (double b : {0.5, -1.5, 2.5, -7.5}) {
      const float expected = crossings.crossing(a, b).time;
      EXPECT_EQ(round_instant<float>(line, Instant{a, b}, counts), expected) << a << " " << b;
    }
}

// locate_voxel's guess comes from a rounded time: with t* = 1001 / (3 * 2^-50) near 2^58.4 (ulp 64),
// RN(t*) - t* = 64/3 (1001 * 2^50 = 3q + 2, and RN(t*) lies 21 1/3 above it), so on axis 1,
// with o = RN(t*) and d = -1, the exact point x = o - t* = 21 1/3 while the guess
// fma(RN(t*), -1, o) is 0: the search gallops up to 32 and bisects down to 21.
TEST(Instant, IndexIsExactWhenTheRoundedGuessIsFarOff) {
  const double d0 = 3 * 0x1p-50, t_rounded = 1001 / d0;
  const Line line{{0, t_rounded, 0}, {d0, -1, 0}, 0};
  exact::PathCounts counts;
  const Instant x_reaches_1001{0, 1001};
  EXPECT_EQ(voxel_at(line, x_reaches_1001, Side::at, counts)[1], 21);
  EXPECT_EQ(voxel_at(line, x_reaches_1001, Side::after, counts)[1], 21);
  EXPECT_EQ(voxel_at(line, x_reaches_1001, Side::before, counts)[1], 21);
  // The mirror, 1000 * 2^50 = 3q + 1: RN(t*) - t* = -64/3, x = -21 1/3, index -22.
  const double t_below = 1000 / d0;
  const Line below{{0, t_below, 0}, {d0, -1, 0}, 0};
  EXPECT_EQ(voxel_at(below, Instant{0, 1000}, Side::at, counts)[1], -22);
}

// A guess beyond 2^40 is no guess: with d0 = 3 * 2^-1000 and d1 = -3 * 2^-900 (so that
// t* d1 = -1001 * 2^100 exactly), o1 = 1001 * 2^100 puts the exact point on x = 0, while the
// rounded time's error, 64/3 * 2^950, times |d1| is 2^56: the guess is replaced by 0.
TEST(Instant, IndexIsExactWhenTheRoundedGuessIsOutOfReach) {
  const Line line{{0, 1001 * 0x1p100, 0}, {3 * 0x1p-1000, -3 * 0x1p-900, 0}, 0};
  exact::PathCounts counts;
  const Instant x_reaches_1001{0, 1001};
  const double t_rounded = 1001 / line.direction[0];
  ASSERT_GE(std::fabs(std::fma(t_rounded, line.direction[1], line.origin[1])), 0x1p40);
  // On the node boundary y = 0 at the instant, moving down: node 0 at and before, -1 after.
  EXPECT_EQ(voxel_at(line, x_reaches_1001, Side::at, counts)[1], 0);
  EXPECT_EQ(voxel_at(line, x_reaches_1001, Side::before, counts)[1], 0);
  EXPECT_EQ(voxel_at(line, x_reaches_1001, Side::after, counts)[1], -1);
}

// Where a coordinate is exact (an axis that does not move, or the crossing's own axis on its
// boundary), locate_voxel compares it with the faces exactly rather than trusting floor(x + h),
// which may round across a face: in cells, x = 1/2 - 2^-54 (the double below 1/2) has
// fl(x + 1/2) = 1 (a tie, to even), yet lies in cell 0, [-1/2, 1/2).
TEST(Instant, ExactCoordinatesAreLocatedAcrossARoundedFloor) {
  exact::PathCounts counts;
  const Instant half_way{-1, 0.5};
  const Line still_x{{0.5 - 0x1p-54, 0, 0}, {0, 1, 1}, 0.5};
  const InstantVoxel below_half = locate_voxel(still_x, half_way, counts);
  EXPECT_EQ(below_half.at[0], 0);
  EXPECT_EQ(below_half.on_face & 1u, 0u);
  // x = 1/2 itself is cell 1's lower face.
  const Line on_face_x{{0.5, 0, 0}, {0, 1, 1}, 0.5};
  const InstantVoxel at_half = locate_voxel(on_face_x, half_way, counts);
  EXPECT_EQ(at_half.at[0], 1);
  EXPECT_EQ(at_half.on_face & 1u, 1u);
  // The crossing y = 2.5 of axis 1 is on cell 3's lower face, whatever the rounded time.
  const Line moving{{0.1, 0.3, -0.7}, {0.37, -1.3, 0.011}, 0.5};
  const InstantVoxel crossing = locate_voxel(moving, Instant{1, 2.5}, counts);
  EXPECT_EQ(crossing.at[1], 3);
  EXPECT_EQ(crossing.on_face & 2u, 2u);
  // Just after it, moving down, the point is in cell 2.
  EXPECT_EQ(crossing.on(Side::after, moving)[1], 2);
}

// Parameter values compare as values, and an infinite value on either side decides.
TEST(Instant, ValuesAndInfiniteValuesCompareOnEitherSide) {
  const Line line = Line::of(tie_ray, Convention::node);
  exact::PathCounts counts;
  const double inf = std::numeric_limits<double>::infinity();
  const Instant crossing{0, 1.0};  // t = 1/2
  EXPECT_EQ(compare(line, Instant{-1, 0.25}, Instant{-1, 0.25}, counts), 0);
  EXPECT_EQ(compare(line, Instant{-1, 0.25}, Instant{-1, 0.5}, counts), -1);
  EXPECT_EQ(compare(line, Instant{-1, 0.5}, Instant{-1, 0.25}, counts), 1);
  EXPECT_EQ(compare(line, crossing, Instant{-1, inf}, counts), -1);
  EXPECT_EQ(compare(line, crossing, Instant{-1, -inf}, counts), 1);
  EXPECT_EQ(compare(line, crossing, Instant{-1, 0.5}, counts), 0);
}

// The transition between consecutive blocks is the face the changed axis crossed; between a
// block and itself there is none.
TEST(Instant, TransitionIsTheCrossedFaceOrNone) {
  const Line line = Line::of(tie_ray, Convention::cell);
  const Instant up = transition(line, Index3{0, 4, 0}, Index3{0, 8, 0});
  EXPECT_EQ(up.axis, 1);
  EXPECT_EQ(up.value, 7.5);  // block 8's lower face, moving +
  const Instant down = transition(line, Index3{0, 4, 0}, Index3{-4, 4, 0});
  EXPECT_EQ(down.axis, 0);
  EXPECT_EQ(down.value, -0.5);  // block 0's lower face, moving -
  const Instant none = transition(line, Index3{0, 4, 0}, Index3{0, 4, 0});
  EXPECT_EQ(none.axis, -1);
  EXPECT_TRUE(std::isnan(none.value));
}

}  // namespace
}  // namespace celldda::tree
