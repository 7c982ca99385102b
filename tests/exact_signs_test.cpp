// The exact signs behind start and end cells: sign_of_sum (two_sum expansions) against the
// exact accumulator on seeded random terms across magnitudes, and locate() on points exactly
// on, and one ulp either side of, cell and node boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/expansion_sign.hpp"
#include "celldda/exact/location.hpp"

namespace celldda::exact {
namespace {

TEST(ExactSigns, SignOfSumMatchesAccumulator) {
  const unsigned seed = 99;
  std::printf("seed %u\n", seed);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-1000, 1000);
  for (int trial = 0; trial < 50000; ++trial) {
    std::array<double, 4> terms{};
    for (double& t : terms) t = std::ldexp(unit(random), exponent(random) / (1 + trial % 50));
    if (trial % 4 == 0) terms[3] = -(terms[0] + terms[1]);  // near-cancellation
    if (trial % 8 == 1) terms[2] = -terms[0], terms[3] = -terms[1];  // exact cancellation
    ExactAccumulator sum;
    for (double t : terms) sum.add(t);
    ASSERT_EQ(sign_of_sum(terms), sum.sign()) << "trial " << trial << " terms " << terms[0] << " "
                                              << terms[1] << " " << terms[2] << " " << terms[3];
  }
}

TEST(ExactSigns, LocateOnAndBesideBoundaries) {
  PathCounts counts;
  const double cell = 0.5, node = 0.0;
  // Exactly on a boundary: floor puts the point on the + side.
  EXPECT_EQ(locate(0.5, 1, 0, cell, counts).index, 1);
  EXPECT_EQ(locate(-0.5, 1, 0, cell, counts).index, 0);
  EXPECT_EQ(locate(2, -1, 0, node, counts).index, 2);
  EXPECT_EQ(locate(0.25, 1, 0.25, cell, counts).index, 1);         // 0.25 + 0.25 = 1/2
  EXPECT_EQ(locate(0.1, 3, 0.1, node, counts).index, 0);           // 0.4 exactly, in node 0
  // One ulp either side, where fma(t, d, o) rounds onto the boundary.
  const double below = std::nextafter(0.5, 0.0), above = std::nextafter(0.5, 1.0);
  EXPECT_EQ(locate(below, 1, 0, cell, counts).index, 0);
  EXPECT_EQ(locate(above, 1, 0, cell, counts).index, 1);
  EXPECT_EQ(locate(0.5, 1, -0x1p-80, cell, counts).index, 0);      // 0.5 - 2^-80
  EXPECT_EQ(locate(0.5, -0x1p-80, 1, cell, counts).index, 0);
  EXPECT_EQ(locate(3, 0x1p-1074, 1, node, counts).index, 3);       // a subnormal step up
  EXPECT_EQ(locate(3, -0x1p-1074, 1, node, counts).index, 2);      // and down
  EXPECT_EQ(locate(3, -0x1p-1074, 0x1p-1074, node, counts).index, 2);  // product 2^-2148
  EXPECT_GE(counts.location_fallbacks, 1u);  // that last product underflows
  // Far beyond int32: not located.
  EXPECT_FALSE(locate(0x1p41, 1, 0, cell, counts).in_range);
  EXPECT_FALSE(locate(0, 0x1p1000, 0x1p1000, cell, counts).in_range);
}

}  // namespace
}  // namespace celldda::exact
