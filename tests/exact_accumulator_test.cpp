// The exact accumulator against integer arithmetic: sums of products of integers scaled by
// powers of two across the whole double range, subnormals included, where __int128 knows
// the exact sign. Random cases take an explicit seed and print it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "celldda/exact/exact_accumulator.hpp"

namespace celldda::exact {
namespace {

TEST(ExactAccumulator, SpecialValues) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double big = std::numeric_limits<double>::max();
  {
    ExactAccumulator sum;  // 1 + 2^-1074 - 1: rounding would say 0
    sum.add(1);
    sum.add(tiny);
    sum.add(-1);
    EXPECT_EQ(sum.sign(), 1);
  }
  {
    ExactAccumulator sum;  // products of subnormals, 2^-2148, against each other
    sum.add_product(tiny, tiny);
    sum.add_product(-tiny, tiny);
    EXPECT_EQ(sum.sign(), 0);
    sum.add_product(-tiny, tiny, -2);
    EXPECT_EQ(sum.sign(), -1);
  }
  {
    ExactAccumulator sum;  // the largest products cancel exactly
    sum.add_product(big, big, 2);
    sum.add_product(big, -big, 2);
    EXPECT_EQ(sum.sign(), 0);
    sum.add_product(big, big);
    sum.add_product(-tiny, tiny);
    EXPECT_EQ(sum.sign(), 1);
  }
  {
    ExactAccumulator sum;  // a borrow that ripples through every limb
    sum.add_product(tiny, tiny, -2);
    sum.add_product(-big, big, 2);
    sum.add_product(big, big, 2);
    EXPECT_EQ(sum.sign(), 1);
    ExactAccumulator zero;
    zero.add(0.0);
    zero.add_product(0.0, -big);
    EXPECT_EQ(zero.sign(), 0);
  }
}

TEST(ExactAccumulator, KeepsTheLowestBitsOfEveryTerm) {
  // (1 + 2^-52)^2 = 1 + 2^-51 + 2^-104: the last bit sits in the product's lowest word.
  const double a = 1 + 0x1p-52;
  for (int scale : {0, 1, -2}) {
    ExactAccumulator sum;
    sum.add_product(a, a, scale);
    sum.add(-(1 + 0x1p-51), scale);
    EXPECT_EQ(sum.sign(), 1) << "scale " << scale;
    sum.add(-0x1p-104, scale);
    EXPECT_EQ(sum.sign(), 0) << "scale " << scale;
  }
  // The same at the bottom of the range: products of subnormals, 2^-2148 apart.
  ExactAccumulator sum;
  sum.add_product(0x3p-1074, 0x5p-1074);
  sum.add_product(-0x1p-1074, 0xfp-1074);
  EXPECT_EQ(sum.sign(), 0);
  sum.add_product(0x1p-1074, 0x1p-1074);
  EXPECT_EQ(sum.sign(), 1);
}

TEST(ExactAccumulator, ScaledIntegerSumsOfProducts) {
  const unsigned seed = 20261213;
  std::printf("seed %u\n", seed);
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<std::int64_t> integer(-(std::int64_t{1} << 40), std::int64_t{1} << 40);
  std::uniform_int_distribution<int> scale(-1074, 930);
  for (int trial = 0; trial < 20000; ++trial) {
    // a_i * 2^p * b_i * 2^q with p, q >= -1074 so every factor is an exact double; the
    // reference is the sign of sum a_i b_i in 128-bit integers.
    const int p = scale(random), q = std::max(-1074, std::min(930, scale(random)));
    ExactAccumulator sum;
    __extension__ __int128 reference = 0;
    const int terms = 1 + trial % 5;
    const auto add = [&](std::int64_t a, std::int64_t b) {
      sum.add_product(std::ldexp(static_cast<double>(a), p), std::ldexp(static_cast<double>(b), q));
      reference += static_cast<decltype(reference)>(a) * b;
    };
    for (int i = 0; i < terms; ++i) {
      const std::int64_t a = integer(random), b = integer(random);
      add(a, b);
      if (trial % 3 == 0) add(-a, b);  // exact cancellation: the sum hangs on what is left
    }
    if (trial % 3 == 0) add(trial % 2 ? 1 : -1, 1);  // one unit of the lowest place
    const int expected = reference > 0 ? 1 : reference < 0 ? -1 : 0;
    ASSERT_EQ(sum.sign(), expected) << "seed " << seed << " trial " << trial << " p " << p << " q " << q;
  }
}

}  // namespace
}  // namespace celldda::exact
