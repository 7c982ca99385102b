// The exact rounding search (round_quotient_exactly), called directly on the inputs the fast
// paths hand it rarely or never, as double-conversion forces its slow path: quotients at the
// largest finite value of each precision (the search must not step past it), and exact
// midpoints whose first estimate is the odd neighbour (ties to even then move the estimate).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "celldda/exact/rounded_quotient.hpp"

namespace celldda::exact {
namespace {

template <class T>
class RoundingFallback : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(RoundingFallback, Precisions);

TYPED_TEST(RoundingFallback, LargestFiniteQuotientsStayFinite) {
  using T = TypeParam;
  constexpr T largest = std::numeric_limits<T>::max();
  const double big = largest;  // exact in double
  EXPECT_EQ(round_quotient_exactly<T>({big, 0}, 1), largest);
  EXPECT_EQ(round_quotient_exactly<T>({-big, 0}, 1), -largest);
  EXPECT_EQ(round_quotient_exactly<T>({big / 2, 0}, 0.5), largest);    // through a division
  EXPECT_EQ(round_quotient_exactly<T>({big, 0}, -1), -largest);
  // One unit in the last place below the largest value: the search steps down once.
  const T below = std::nextafter(largest, T(0));
  EXPECT_EQ(round_quotient_exactly<T>({double(below), 0}, 1), below);
}

TEST(RoundingFallback, DoubleMidpointsNextToAnOddEstimateGoToTheEvenNeighbour) {
  // n.hi = 1 + 2^-52 is the estimate, last bit odd. The pairs are not canonical (a canonical
  // hi would already be the even neighbour); the search needs only hi + lo to be n.
  const double odd = 1 + 0x1p-52;
  // n = odd + 2^-53, the midpoint above the estimate: up to 1 + 2^-51 (even).
  EXPECT_EQ(round_quotient_exactly<double>({odd, 0x1p-53}, 1), 1 + 0x1p-51);
  // n = odd - 2^-53, the midpoint below it: down to 1 (even).
  EXPECT_EQ(round_quotient_exactly<double>({odd, -0x1p-53}, 1), 1.0);
  // Mirrored by the sign of d.
  EXPECT_EQ(round_quotient_exactly<double>({odd, 0x1p-53}, -1), -(1 + 0x1p-51));
}

TEST(RoundingFallback, FloatMidpointsNextToAnOddEstimateGoToTheEvenNeighbour) {
  // For float the estimate is the double n.hi / d rounded to float, so an exact float
  // midpoint m = n / d yields an odd estimate only when n.hi / d is off m by n.lo / d. The
  // divisors were found by a seeded search (mt19937_64 seed 1, d in [0.5, 2)) for n =
  // two_product(m, d) whose n.hi / d falls on the odd side of m.
  const double above = 2 - 0x1p-24;  // midpoint of 2 - 2^-23 (odd) and 2 (even)
  const double d_up = 0x1.694ec2d2b9936p+0;
  ASSERT_EQ(static_cast<float>(two_product(above, d_up).hi / d_up), 2 - 0x1p-23f);
  EXPECT_EQ(round_quotient_exactly<float>(two_product(above, d_up), d_up), 2.0f);
  const double below = 2 - 3 * 0x1p-24;  // midpoint of 2 - 2^-22 (even) and 2 - 2^-23 (odd)
  const double d_down = 0x1.2dcccf1a73fddp-1;
  ASSERT_EQ(static_cast<float>(two_product(below, d_down).hi / d_down), 2 - 0x1p-23f);
  EXPECT_EQ(round_quotient_exactly<float>(two_product(below, d_down), d_down), 2 - 0x1p-22f);
}

}  // namespace
}  // namespace celldda::exact
