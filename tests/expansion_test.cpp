// The exact expansions behind the sphere predicates' fallback (exact/expansion.hpp): the
// sign of sums and products against facts that need no expansion. For doubles x and y,
// sign(x + y) = sign(fl(x + y)) (rounding is monotone and a nonzero sum of doubles does not
// round to 0), and x + y - fl(x + y) is two_sum's exact low part; two_product's parts give
// the exact product. Expansions of such sums hold components of both signs, the largest last.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/expansion.hpp"

namespace celldda::exact {
namespace {

int sign_of(double x) { return (x > 0) - (x < 0); }

TEST(Expansion, ComponentsOfBothSignsTakeTheLargestSign) {
  EXPECT_EQ((Expansion(1) - Expansion(0x1p-60)).sign(), 1);
  EXPECT_EQ((Expansion(-1) + Expansion(0x1p-60)).sign(), -1);
  EXPECT_EQ((Expansion(1) - Expansion(1)).sign(), 0);
  EXPECT_EQ(Expansion().sign(), 0);
  EXPECT_EQ(Expansion(0x1p-30, -0x1p-90).sign(), 1);
  // (1 + 2^-40)(1 - 2^-40) = 1 - 2^-80
  EXPECT_EQ((Expansion(1 + 0x1p-40) * Expansion(1 - 0x1p-40) - Expansion(1)).sign(), -1);
}

TEST(Expansion, SumsAndProductsOfRandomDoublesAreExact) {
  const std::uint64_t seed = 20261219;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-80, 80);
  for (int i = 0; i < 20000; ++i) {
    const double x = std::ldexp(unit(random), exponent(random));
    const double y = std::ldexp(unit(random), exponent(random));
    const Expansion sum = Expansion(x) + Expansion(y);
    ASSERT_EQ(sum.sign(), sign_of(x + y)) << std::hexfloat << x << " + " << y;
    const TwoTerm s = two_sum(x, y);
    ASSERT_EQ((sum - Expansion(s.hi)).sign(), sign_of(s.lo)) << std::hexfloat << x << " + " << y;
    const TwoTerm p = two_product(x, y);
    const Expansion product = Expansion(x) * Expansion(y);
    ASSERT_EQ((product - Expansion(p.hi)).sign(), sign_of(p.lo)) << std::hexfloat << x << " * " << y;
    ASSERT_EQ((product - Expansion(p.hi, p.lo)).sign(), 0) << std::hexfloat << x << " * " << y;
  }
}

}  // namespace
}  // namespace celldda::exact
