// Exact mode's tie comparison (ExactCrossings::compare, celldda/exact_dda.hpp) when only one of
// its two cross products n d is outside two_product's exact range ([2^-969, 2^1023], see
// product_is_exact): the guard must send the pair to the exact comparison whichever product it
// is, and the answer is the exact sign. Only double rays reach it: float distances and
// directions are at least 2^-149 and below 2^128, so their products stay inside the range.
#include <gtest/gtest.h>

#include "celldda/exact_dda.hpp"

namespace celldda {
namespace {

// Node boundary 0 on axes 0 and 1, d = (1, 1, 1): the distances are -o exactly, so
// n_x d_y = 2^-969 (inside the range) and n_y d_x = 2^-969 - 2^-1022 (below it). t_x > t_y.
TEST(TieCompareGuard, EitherProductBelowTheRangeGoesExact) {
  const double inside = 0x1p-969, below = 0x1p-969 - 0x1p-1022;
  const Ray<double> ray{{-inside, -below, 0}, {1, 1, 1}, 0, 1};
  ExactCrossings<double> crossings(ray);
  const auto x = crossings.crossing(0, 0.0), y = crossings.crossing(1, 0.0);
  ASSERT_EQ(x.distance.lo, 0.0);
  ASSERT_EQ(y.distance.lo, 0.0);
  EXPECT_EQ(crossings.compare(0, x, 1, y), 1);  // the second product is the one below
  EXPECT_EQ(crossings.path_counts().tie_fallbacks, 1u);
  EXPECT_EQ(crossings.compare(1, y, 0, x), -1);  // the first one
  EXPECT_EQ(crossings.path_counts().tie_fallbacks, 2u);
  EXPECT_EQ(crossings.compare(0, x, 0, x), 0);  // both inside: no fallback
  EXPECT_EQ(crossings.path_counts().tie_fallbacks, 2u);
}

// The same above the range: n = 2^1000 and d_y = 2^23 give n_x d_y = 2^1023 (inside) and, with
// d_x = 2^23 + 2, n_y d_x = 2^1023 (1 + 2^-22) (above). t_x = 2^977 / (1 + 2^-22) < t_y = 2^977.
TEST(TieCompareGuard, EitherProductAboveTheRangeGoesExact) {
  const Ray<double> ray{{-0x1p1000, -0x1p1000, 0}, {0x1p23 + 2, 0x1p23, 1}, 0, 1};
  ExactCrossings<double> crossings(ray);
  const auto x = crossings.crossing(0, 0.0), y = crossings.crossing(1, 0.0);
  EXPECT_EQ(crossings.compare(0, x, 1, y), -1);
  EXPECT_EQ(crossings.path_counts().tie_fallbacks, 1u);
  EXPECT_EQ(crossings.compare(1, y, 0, x), 1);
  EXPECT_EQ(crossings.path_counts().tie_fallbacks, 2u);
}

}  // namespace
}  // namespace celldda
