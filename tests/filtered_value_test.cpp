// The sphere predicates' filter (exact/filtered_value.hpp) against exact expansions
// (exact/expansion.hpp): a sign it decides is the exact sign. On the vanishing identity of
// support/vanishing_identity.hpp (shared with bounded_double_test.cpp), and on products of
// exact pairs.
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
#include "celldda/exact/filtered_value.hpp"
#include "support/vanishing_identity.hpp"

namespace celldda::exact {
namespace {

int sign_of(double x) { return (x > 0) - (x < 0); }

TEST(FilteredValue, ExactValuesDecideTheirOwnSign) {
  for (const double x : {3.0, -0x1p-1000, 0.0, -0.0, std::numeric_limits<double>::denorm_min()})
    EXPECT_EQ(FilteredValue(x).sign(), sign_of(x)) << std::hexfloat << x;
  EXPECT_EQ(FilteredValue(1, -0x1p-60).sign(), 1);
  EXPECT_EQ(FilteredValue(-0x1p-70, 0x1p-200).sign(), -1);
}

TEST(FilteredValue, DecidedSignsAreExact) {
  filter_tests::expect_decided_signs_exact<FilteredValue>(20261218);
}

// Products of exact pairs (err 0, nonzero low parts), minus the exact product's eight parts
// (two_product of each pair of parts), plus delta: the product's own roundings are then the
// only error the bound must hold.
TEST(FilteredValue, ProductsOfExactPairsBoundTheirOwnRoundings) {
  const std::uint64_t seed = 20261220;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(1, 2);
  std::uniform_int_distribution<int> delta_exponent(-160, -40);
  int decided_nonzero = 0, undecided = 0, rounded_decided_nonzero = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a_hi = unit(random), b_hi = unit(random);
    const double a_lo = unit(random) * 0x1p-60, b_lo = -unit(random) * 0x1p-58;
    const double delta = i % 3 == 0 ? 0.0 : std::ldexp(i % 2 ? 1.0 : -1.0, delta_exponent(random));
    FilteredValue filtered = FilteredValue(a_hi, a_lo) * FilteredValue(b_hi, b_lo) + FilteredValue(delta);
    Expansion exact = Expansion(a_hi, a_lo) * Expansion(b_hi, b_lo) + Expansion(delta);
    for (const double x : {a_hi, a_lo})
      for (const double y : {b_hi, b_lo}) {
        const TwoTerm p = two_product(x, y);
        filtered = filtered - FilteredValue(p.hi) - FilteredValue(p.lo);
        exact = exact - Expansion(p.hi) - Expansion(p.lo);
      }
    ASSERT_EQ(exact.sign(), sign_of(delta));
    const int sign = filtered.sign();
    ASSERT_TRUE(sign == sign_of(delta) || sign == FilteredValue::undecided)
        << std::hexfloat << a_hi << " + " << a_lo << " times " << b_hi << " + " << b_lo
        << ", delta " << delta << ": filter " << sign;
    decided_nonzero += sign == sign_of(delta) && delta != 0;
    undecided += sign == FilteredValue::undecided;
    const int rounded = filtered.bounded().sign();  // the value rounded to one double
    ASSERT_TRUE(rounded == sign_of(delta) || rounded == BoundedDouble::undecided)
        << std::hexfloat << a_hi << " + " << a_lo << " times " << b_hi << " + " << b_lo
        << ", delta " << delta << ": rounded " << rounded;
    rounded_decided_nonzero += rounded == sign_of(delta) && delta != 0;
  }
  EXPECT_GT(decided_nonzero, 1000);
  EXPECT_GT(undecided, 1000);
  EXPECT_GT(rounded_decided_nonzero, 1000);
}

// hi + lo = 1 + 2^-60 rounds to 1: the rounded value's bound must cover the 2^-60 dropped.
// (1 + 2^-60) - 1 - 2^-70 is positive, its estimate -2^-70.
TEST(FilteredValue, RoundedToOneDoubleItsBoundCoversTheRounding) {
  const BoundedDouble rest =
      FilteredValue(1, 0x1p-60).bounded() - BoundedDouble(1) - BoundedDouble(0x1p-70);
  EXPECT_EQ(rest.estimate(), -0x1p-70);
  EXPECT_EQ(rest.sign(), BoundedDouble::undecided);  // -1 would be wrong
  EXPECT_EQ((FilteredValue(3, -0x1p-60).bounded() - BoundedDouble(2)).sign(), 1);
}

}  // namespace
}  // namespace celldda::exact
