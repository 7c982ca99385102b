// The error-free building blocks against their usual wrong variants: two_sum must be exact
// whichever operand is larger (FastTwoSum is exact only when |a| >= |b|), two_product's pair
// must be the exact product, and product_is_exact must refuse products that underflow or
// overflow, the ones exact mode's tie comparison may not trust. Exactness is checked in the
// exact accumulator: a + b - hi - lo must be exactly 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"

namespace celldda::exact {
namespace {

bool sum_is_exact(double a, double b, TwoTerm s) {
  ExactAccumulator residual;
  residual.add(a);
  residual.add(b);
  residual.add(-s.hi);
  residual.add(-s.lo);
  return residual.sign() == 0 && s.hi == a + b;
}

TEST(TwoSum, ExactWhenTheSmallerOperandComesFirst) {
  // A boundary minus a far origin: the traversal's two_sum(boundary, -origin).
  EXPECT_EQ(two_sum(0.5, 0x1p60).lo, 0.5);
  EXPECT_EQ(two_sum(0.5, -0x1p60).lo, 0.5);
  EXPECT_EQ(two_sum(-0x1p-1074, 1.0).lo, -0x1p-1074);
  EXPECT_EQ(two_sum(3.0, 0x1.fffffffffffffp+53).lo, 1.0);  // 2^54 + 1 rounds to 2^54
  const unsigned seed = 1212;
  std::printf("seed %u\n", seed);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-1074, 900);  // + 60 stays finite
  for (int trial = 0; trial < 100000; ++trial) {
    const double small = std::ldexp(unit(random), exponent(random) / (1 + trial % 8));
    const double large = std::ldexp(unit(random), exponent(random) / (1 + trial % 8) + 60);
    const double a = trial % 2 ? small : large, b = trial % 2 ? large : small;
    const TwoTerm s = two_sum(a, b);
    ASSERT_TRUE(sum_is_exact(a, b, s)) << "seed " << seed << " trial " << trial << std::hexfloat
                                       << " a " << a << " b " << b << " hi " << s.hi << " lo " << s.lo;
  }
}

TEST(TwoProduct, PairIsTheExactProductInRange) {
  const double a = 1 + 0x1p-52, b = 1 - 0x1p-53;
  const TwoTerm p = two_product(a, b);  // 1 + 2^-53 - 2^-105: just below the midpoint
  ExactAccumulator residual;
  residual.add_product(a, b);
  residual.add(-p.hi);
  residual.add(-p.lo);
  EXPECT_EQ(residual.sign(), 0);
  EXPECT_EQ(p.hi, 1.0);
  EXPECT_EQ(p.lo, 0x1p-53 - 0x1p-105);
  EXPECT_TRUE(product_is_exact(a, b, p.hi));
}

TEST(TwoProduct, ExactnessCheckRefusesUnderflowAndOverflow) {
  // The tie comparison's products: 3 2^-1000 times (2^52 + 1) 2^-152 underflows to 0 with the
  // neighbouring product (3 2^51 + 2) 2^-1052 times 2^-99, although the two differ.
  const double nx = 0x1.8p-999, dy = 0x1.0000000000001p-100, ny = 0x1.8000000000002p-1000, dx = 0x1p-99;
  const TwoTerm left = two_product(nx, dy), right = two_product(ny, dx);
  EXPECT_EQ(compare(left, right), 0);  // what trusting them would decide: a false tie
  EXPECT_FALSE(product_is_exact(nx, dy, left.hi));
  EXPECT_FALSE(product_is_exact(ny, dx, right.hi));
  // Overflow: both products become inf.
  const double big = 0x1.8p+41, huge = 0x1.0000000000001p+983;
  EXPECT_FALSE(product_is_exact(big, huge, two_product(big, huge).hi));
  // The edges of the range it accepts, and zero factors.
  EXPECT_TRUE(product_is_exact(0x1p-500, 0x1p-469, 0x1p-969));
  EXPECT_FALSE(product_is_exact(0x1p-500, 0x1p-470, 0x1p-970));
  EXPECT_TRUE(product_is_exact(0x1p500, 0x1p523, 0x1p1023));
  EXPECT_TRUE(product_is_exact(0.0, std::numeric_limits<double>::max(), 0.0));
  EXPECT_TRUE(product_is_exact(0x1p-1074, 0.0, 0.0));
}

TEST(CompareTwoTerms, LexicographicOnCanonicalPairs) {
  EXPECT_EQ(compare({1, 0x1p-60}, {1, 0x1p-61}), 1);
  EXPECT_EQ(compare({1, -0x1p-60}, {1, 0}), -1);
  EXPECT_EQ(compare({2, -0x1p-54}, {1, 0x1p-53}), 1);
  EXPECT_EQ(compare({-3, 0}, {-3, 0}), 0);
}

}  // namespace
}  // namespace celldda::exact
