// When a product of two doubles is exact as a pair: product_is_exact() at both ends of its
// range (the rounded product in [2^-969, 2^1023], or a zero factor), checked against the exact
// accumulator, and the accumulator's own treatment of zero factors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"

namespace celldda::exact {
namespace {

// sign(a * b - (p.hi + p.lo)), exactly.
int error_sign(double a, double b, TwoTerm p) {
  ExactAccumulator sum;
  sum.add_product(a, b);
  sum.add(-p.hi);
  sum.add(-p.lo);
  return sum.sign();
}

TEST(ProductExactness, InsideTheRangeThePairIsTheProduct) {
  const double third = 1.0 / 3;
  for (double scale : {0x1p-969, 0x1p-500, 1.0, 0x1p500, 0x1p1022}) {
    const double a = third, b = scale * 3 * (1 + 0x1p-30);  // a * b = scale (1 + 2^-30) - tiny
    const TwoTerm p = two_product(a, b);
    ASSERT_TRUE(product_is_exact(a, b, p.hi)) << scale;
    EXPECT_EQ(error_sign(a, b, p), 0) << scale;
  }
}

TEST(ProductExactness, BeyondEitherEndItIsNotTrusted) {
  // Below 2^-969 the error may have bits under 2^-1074: here it does, and the pair is wrong.
  const double a = 1 + 0x1p-52, b = 0x1p-1000 * (1 + 0x1p-51);
  const TwoTerm tiny = two_product(a, b);
  EXPECT_FALSE(product_is_exact(a, b, tiny.hi));
  EXPECT_NE(error_sign(a, b, tiny), 0);
  // Above 2^1023 (and at overflow to infinity) the pair is not trusted either.
  const double large = 0x1p600;
  EXPECT_FALSE(product_is_exact(large, 0x1p424, large * 0x1p424));             // 2^1024 = inf
  EXPECT_FALSE(product_is_exact(-large, large, -large * large));
  const double above = std::nextafter(0x1p1023, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(product_is_exact(above, 1, above));
  EXPECT_TRUE(product_is_exact(0x1p1023, 1, 0x1p1023));
  EXPECT_TRUE(product_is_exact(0x1p-969, 1, 0x1p-969));
  EXPECT_FALSE(product_is_exact(0x1p-970, 1, 0x1p-970));
}

TEST(ProductExactness, ZeroFactorsAreExactAndAddNothing) {
  const double huge = std::numeric_limits<double>::max(), tiny = 0x1p-1074;
  EXPECT_TRUE(product_is_exact(0.0, huge, 0.0));
  EXPECT_TRUE(product_is_exact(tiny, -0.0, -0.0));
  ExactAccumulator sum;
  sum.add(tiny);
  sum.add_product(-huge, 0.0);  // either factor zero: nothing added
  sum.add_product(0.0, -huge);
  sum.add(0.0);
  EXPECT_EQ(sum.sign(), 1);
  sum.add_product(-tiny, 1);
  EXPECT_EQ(sum.sign(), 0);
}

}  // namespace
}  // namespace celldda::exact
