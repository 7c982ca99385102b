// The sphere predicates' first filter (exact/bounded_double.hpp) against exact expansions
// (exact/expansion.hpp): a sign it decides is the exact sign. On the vanishing identity of
// support/vanishing_identity.hpp (shared with filtered_value_test.cpp), on each operation's own
// rounding, and on an operand's error carried through a product.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>

#include "celldda/exact/bounded_double.hpp"
#include "celldda/exact/error_free.hpp"
#include "celldda/exact/expansion.hpp"
#include "support/vanishing_identity.hpp"

namespace celldda::exact {
namespace {

int sign_of(double x) { return (x > 0) - (x < 0); }

TEST(BoundedDouble, ExactValuesDecideTheirOwnSign) {
  for (const double x : {3.0, -0x1p-1000, 0.0, -0.0, std::numeric_limits<double>::denorm_min()})
    EXPECT_EQ(BoundedDouble(x).sign(), sign_of(x)) << std::hexfloat << x;
  EXPECT_EQ(BoundedDouble(5, 0).sign(), 1);  // hi + 0 is exact
  // 1 - 2^-60 rounds to 1: decided all the same, its bound being far below 1.
  EXPECT_EQ(BoundedDouble(1, -0x1p-60).sign(), 1);
  // -2^-70 + 2^-20 rounds to 2^-20 (up to its ulp): still positive and decided.
  EXPECT_EQ(BoundedDouble(-0x1p-70, 0x1p-20).sign(), 1);
}

TEST(BoundedDouble, DecidedSignsAreExact) {
  filter_tests::expect_decided_signs_exact<BoundedDouble>(20261221);
}

// One rounded product or sum of exact doubles, minus its exact value (two_product's or
// two_sum's two parts, error-free), plus delta: the operation's own rounding is then the only
// error the bound must hold, and a bound without it decides the residue's sign.
TEST(BoundedDouble, EachOperationBoundsItsOwnRounding) {
  const std::uint64_t seed = 20261222;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(1, 2);
  std::uniform_int_distribution<int> delta_exponent(-120, -40);
  int decided_nonzero = 0, undecided = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a = unit(random), b = unit(random) * 0x1p-30;
    const double delta = i % 3 == 0 ? 0.0 : std::ldexp(i % 2 ? 1.0 : -1.0, delta_exponent(random));
    const bool product = i % 2 == 0;
    const TwoTerm exact = product ? two_product(a, b) : two_sum(a, b);  // a op b = hi + lo
    const BoundedDouble rounded = product ? BoundedDouble(a) * BoundedDouble(b)
                                          : BoundedDouble(a) + BoundedDouble(b);
    const BoundedDouble residue = rounded - BoundedDouble(exact.hi) - BoundedDouble(exact.lo);
    const int s = (residue + BoundedDouble(delta)).sign();
    ASSERT_TRUE(s == sign_of(delta) || s == BoundedDouble::undecided)
        << std::hexfloat << (product ? "product " : "sum ") << a << " " << b << " delta " << delta;
    decided_nonzero += s == sign_of(delta) && delta != 0;
    undecided += s == BoundedDouble::undecided;
  }
  EXPECT_GT(decided_nonzero, 1000);
  EXPECT_GT(undecided, 1000);
}

// An operand's own error carried through a product, on either side. b is 1 plus 2^-60 added
// 1024 times: each sum rounds back to 1, so b's value is 1 while the exact one is 1 + 2^-50,
// and only b's accumulated bound (about 2^-43) covers that. c b - c - c 2^-50 + delta is
// exactly delta; a product that dropped b's error would be left with about u c and decide the
// residue -c 2^-50, which is larger.
TEST(BoundedDouble, AProductCarriesEachOperandsError) {
  const std::uint64_t seed = 20261223;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(1, 2);
  std::uniform_int_distribution<int> delta_exponent(-60, 0);
  BoundedDouble b(1);
  for (int k = 0; k < 1024; ++k) b = b + BoundedDouble(0x1p-60);
  int decided_nonzero = 0, undecided = 0;
  for (int i = 0; i < 20000; ++i) {
    const double c = unit(random) * 0x1p30;
    const double delta = i % 3 == 0 ? 0.0 : std::ldexp(i % 2 ? 1.0 : -1.0, delta_exponent(random));
    const BoundedDouble product = i % 2 == 0 ? BoundedDouble(c) * b : b * BoundedDouble(c);
    const BoundedDouble residue = product - BoundedDouble(c) - BoundedDouble(c * 0x1p-50);
    const int s = (residue + BoundedDouble(delta)).sign();
    ASSERT_TRUE(s == sign_of(delta) || s == BoundedDouble::undecided)
        << std::hexfloat << "c " << c << " delta " << delta << (i % 2 == 0 ? " c b" : " b c");
    decided_nonzero += s == sign_of(delta) && delta != 0;
    undecided += s == BoundedDouble::undecided;
  }
  EXPECT_GT(decided_nonzero, 1000);
  EXPECT_GT(undecided, 1000);
}

}  // namespace
}  // namespace celldda::exact
