// round_crossing_exactly (celldda/world/world_exact.hpp), the world traversal's exact rounding,
// on hand-made numerators N = T - o (boundary m = 0): exact ties at midpoints, broken to the
// even neighbour whichever neighbour the search starts from, in float and double; a float
// midpoint sent by the filter (round_crossing) to the search; a start one value off on either
// side; and times at the largest finite value.
//
// The tie cases were found by a search over d (exact rationals): N = M d for a midpoint M
// between two values of T, held exactly as N.hi + N.lo, where RN(N.hi / d) (the search's start)
// is M's odd neighbour, so that the even one is reached only through the tie rule.
#include <gtest/gtest.h>

#include <limits>

#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/ieee.hpp"
#include "celldda/exact/path_counts.hpp"
#include "celldda/world/world_exact.hpp"

namespace celldda::world {
namespace {

// The axis whose numerator at m = 0 is n_hi + n_lo exactly (T = n_lo, small as a map's
// translation is; o = -n_hi), for n_lo at most half an ulp of n_hi: offset = (n_hi, n_lo).
WorldAxis axis_with_numerator(double n_hi, double n_lo, double d) {
  return WorldAxis::of(-n_hi, d, n_lo, 1);
}

// Whether n_hi + n_lo = (q + gap / 2) d exactly: N / d is the midpoint next to q.
bool is_midpoint_times(double n_hi, double n_lo, double q, double gap, double d) {
  exact::ExactAccumulator sum;
  sum.add(n_hi, 1);
  sum.add(n_lo, 1);
  sum.add_product(-q, d, 1);
  sum.add_product(-gap, d);
  return sum.sign() == 0;
}

TEST(WorldRoundingTies, FloatTieGoesEvenFromTheOddNeighbourBelow) {
  const float odd = 0x1.9d7f42p+0f, even = 0x1.9d7f44p+0f;  // next_up(odd)
  const double d = 0x1.91457e8bc5f40p+0, n_hi = 0x1.44124bd33ae83p+1, n_lo = 0x1.9b5b8p-53;
  ASSERT_TRUE(is_midpoint_times(n_hi, n_lo, odd, double(even) - odd, d));
  ASSERT_EQ(static_cast<float>(n_hi / d), odd);  // the search starts below
  ASSERT_FALSE(exact::has_even_significand(odd));
  EXPECT_EQ(round_crossing_exactly<float>(axis_with_numerator(n_hi, n_lo, d), 0), even);
}

// round_crossing, the filter in front of the search: N / d is a float midpoint, which the
// corrected double rounding gets exactly, and a float midpoint goes to the exact search.
TEST(WorldRoundingTies, FloatMidpointPassesTheFilterToTheSearch) {
  const float even = 0x1.9d7f44p+0f;
  const double d = 0x1.91457e8bc5f40p+0, n_hi = 0x1.44124bd33ae83p+1, n_lo = 0x1.9b5b8p-53;
  exact::PathCounts counts;
  EXPECT_EQ(round_crossing<float>(axis_with_numerator(n_hi, n_lo, d), 0, 1 / d, counts), even);
  EXPECT_EQ(counts.roundings, 1u);
  EXPECT_EQ(counts.rounding_fallbacks, 1u);
}

TEST(WorldRoundingTies, FloatTieGoesEvenFromTheOddNeighbourAbove) {
  const float odd = 0x1.a68ecep+0f, even = 0x1.a68eccp+0f;  // next_down(odd)
  const double d = 0x1.906458df1b47cp+0, n_hi = 0x1.4a726164b6f21p+1, n_lo = -0x1.db6168p-53;
  ASSERT_TRUE(is_midpoint_times(n_hi, n_lo, odd, double(even) - odd, d));
  ASSERT_EQ(static_cast<float>(n_hi / d), odd);  // the search starts above
  ASSERT_FALSE(exact::has_even_significand(odd));
  EXPECT_EQ(round_crossing_exactly<float>(axis_with_numerator(n_hi, n_lo, d), 0), even);
}

TEST(WorldRoundingTies, DoubleTieGoesEvenFromTheOddNeighbourBelow) {
  const double odd = 0x1.29c7fb1ad1797p+0, even = 0x1.29c7fb1ad1798p+0;
  const double d = 3, n_hi = 0x1.beabf8a83a363p+1, n_lo = 0x1p-53;
  ASSERT_TRUE(is_midpoint_times(n_hi, n_lo, odd, even - odd, d));
  ASSERT_EQ(n_hi / d, odd);
  EXPECT_EQ(round_crossing_exactly<double>(axis_with_numerator(n_hi, n_lo, d), 0), even);
}

TEST(WorldRoundingTies, DoubleTieGoesEvenFromTheOddNeighbourAbove) {
  const double odd = 0x1.268fe15e871a7p+0, even = 0x1.268fe15e871a6p+0;
  const double d = 3, n_hi = 0x1.b9d7d20dcaa7ap+1, n_lo = -0x1p-53;
  ASSERT_TRUE(is_midpoint_times(n_hi, n_lo, odd, even - odd, d));
  ASSERT_EQ(n_hi / d, odd);
  EXPECT_EQ(round_crossing_exactly<double>(axis_with_numerator(n_hi, n_lo, d), 0), even);
}

// N = 1 + 2^-24 + 2^-80: RN_float(N.hi) = 1 (the tie below goes even), but N is past the
// midpoint: one step up to 1 + 2^-23. N = 1 + 3 * 2^-24 - 2^-80 the same way down, from
// 1 + 2^-22 to 1 + 2^-23.
TEST(WorldRoundingTies, FloatStartOneOffMovesOnce) {
  EXPECT_EQ(round_crossing_exactly<float>(axis_with_numerator(1 + 0x1p-24, 0x1p-80, 1), 0),
            1 + 0x1p-23f);
  EXPECT_EQ(round_crossing_exactly<float>(axis_with_numerator(1 + 3 * 0x1p-24, -0x1p-80, 1), 0),
            1 + 0x1p-23f);
}

// Times at the largest finite value: N = FLT_MAX + 2^102 is below FLT_MAX's upper midpoint
// (FLT_MAX + 2^103), so RN_float is FLT_MAX although N.hi / d is above it; likewise negated,
// and N = DBL_MAX + 1/2 in double.
TEST(WorldRoundingTies, TimesAtTheLargestFiniteValue) {
  constexpr float float_max = std::numeric_limits<float>::max();
  constexpr double double_max = std::numeric_limits<double>::max();
  EXPECT_EQ(round_crossing_exactly<float>(axis_with_numerator(double(float_max) + 0x1p102, 0, 1), 0),
            float_max);
  EXPECT_EQ(round_crossing_exactly<float>(axis_with_numerator(-double(float_max) - 0x1p102, 0, 1), 0),
            -float_max);
  EXPECT_EQ(round_crossing_exactly<double>(axis_with_numerator(double_max, 0.5, 1), 0), double_max);
  EXPECT_EQ(round_crossing_exactly<double>(axis_with_numerator(-double_max, -0.5, 1), 0), -double_max);
}

}  // namespace
}  // namespace celldda::world
