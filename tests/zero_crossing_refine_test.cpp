// refine_crossing (celldda/tree/zero_crossing.hpp) on hand-made crossings: with no active
// voxel of the start's sign before the crossing, sample a is the start voxel at t_start and
// its value, not an empty `before`; the bound's radius R is the convention's; the hit stays in
// [s_a, s_b] where the rounded interpolation would leave it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "celldda/tree/zero_crossing.hpp"

namespace celldda::tree {
namespace {

// Start at t = 2 with value 1.5, crossing voxel [3, 4] with value -0.5: s_a = 2, s_b = 3.5,
// w = 1.5 / 2 = 3/4, t = 2 + 3/4 * 1.5 = 3.125 (every step exact). The bound is R + L (s_b - s_a)
// plus terms of a few ulps of the times, L = 1, R = sqrt(3)/2 for cells.
TEST(RefineCrossing, WithoutBeforeInterpolatesFromTheStart) {
  ZeroCrossing<double, float> c;
  c.outcome = CrossingOutcome::found;
  c.t_start = 2;
  c.start_value = 1.5f;
  c.crossing = ValuedEntry<double, float>{ActiveEntry<double>{{3, 0, 0}, 3, 4, 0}, -0.5f};
  c.has_before = false;
  // A `before` that must not be read: were it used, t would lie in [0.5, 3.5] off 3.125.
  c.before = ValuedEntry<double, float>{ActiveEntry<double>{{0, 0, 0}, 0, 1, 0}, 4.0f};
  const Ray<double> ray{{-0.5, 0, 0}, {1, 0, 0}, 0, 10};
  const RefinedHit hit = refine_crossing(c, ray, Convention::cell);
  EXPECT_EQ(hit.t, 3.125);
  const double lower = std::sqrt(3.0) / 2 + 1.5;
  EXPECT_GT(hit.bound, lower);
  // The rest: u m + 2^-49 (|s_a| + |s_b|) = 4 * 2^-53 + 5.5 * 2^-49, and the factor 1 + 2^-48.
  EXPECT_LT(hit.bound, lower + 0x1p-44);
}

// The same crossing in the node convention: a node voxel's value point is its lower corner, so
// R = sqrt(3) (the farthest point of its box), twice the cell's.
TEST(RefineCrossing, NodeBoundTakesTheCornerRadius) {
  ZeroCrossing<double, float> c;
  c.outcome = CrossingOutcome::found;
  c.t_start = 2;
  c.start_value = 1.5f;
  c.crossing = ValuedEntry<double, float>{ActiveEntry<double>{{3, 0, 0}, 3, 4, 0}, -0.5f};
  const Ray<double> ray{{0, 0, 0}, {1, 0, 0}, 0, 10};
  const RefinedHit hit = refine_crossing(c, ray, Convention::node);
  EXPECT_EQ(hit.t, 3.125);
  const double lower = std::sqrt(3.0) + 1.5;
  EXPECT_GT(hit.bound, lower);
  EXPECT_LT(hit.bound, lower + 0x1p-44);
}

// w = v_a / (v_a - v_b) rounds to 1 (|v_b| is tiny beside v_a), and s_a + 1 * fl(s_b - s_a)
// rounds one ulp above s_b here (fl(s_b - s_a) is above the exact difference): found by a
// seeded search over random chords (seed 7, the first hit). The clamp keeps the hit at s_b, the
// end of the interval it must lie in. Both samples are zero-length entries, so s_a and s_b are
// their times.
TEST(RefineCrossing, RoundedInterpolationPastTheChordIsClamped) {
  const double s_a = -0x1.e929db753e919p+1, s_b = 0x1.5675ea78d3c34p+0;
  ASSERT_GT(s_a + 1.0 * (s_b - s_a), s_b);  // what the clamp is for
  ZeroCrossing<double, float> c;
  c.outcome = CrossingOutcome::found;
  c.t_start = s_a - 1;
  c.start_value = 1.0f;
  c.has_before = true;
  c.before = ValuedEntry<double, float>{ActiveEntry<double>{{0, 0, 0}, s_a, s_a, 0}, 0x1.936db6p+5f};
  c.crossing = ValuedEntry<double, float>{ActiveEntry<double>{{5, 0, 0}, s_b, s_b, 0}, -0x1.4484cp-100f};
  const Ray<double> ray{{0, 0, 0}, {1, 0, 0}, -10, 10};
  const RefinedHit hit = refine_crossing(c, ray, Convention::cell);
  EXPECT_EQ(hit.t, s_b);
}

}  // namespace
}  // namespace celldda::tree
