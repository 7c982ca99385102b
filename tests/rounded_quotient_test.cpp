// Correctly rounded crossing times: hand-picked midpoints and near-midpoints that only an
// exact decision gets right, then the fast paths checked against the exact midpoint search on
// seeded random quotients, with the proof that the fast paths serve almost every case and
// that the fallback ran. A failure prints FAIL with every input and both answers in %a.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "celldda/exact/rounded_quotient.hpp"

namespace celldda::exact {
namespace {

template <class T>
T rounded(double hi, double lo, double d) {
  PathCounts counts;
  return round_quotient<T>({hi, lo}, d, 1 / d, counts);
}

TEST(RoundedQuotient, DoubleMidpointsTieToEven) {
  // 1 + 2^-53 is the midpoint of 1 and 1 + 2^-52: ties go to the even 1.
  EXPECT_EQ(rounded<double>(1, 0x1p-53, 1), 1.0);
  // A hair above the midpoint goes up, a hair below stays.
  EXPECT_EQ(rounded<double>(1 + 0x1p-52, -0x1p-53, 1), 1.0);
  EXPECT_EQ(rounded<double>(1, 0x1p-53, 1 - 0x1p-53), 1 + 0x1p-52);
  // 1 + 3 * 2^-53: midpoint of 1 + 2^-52 (odd) and 1 + 2^-51 (even): up to the even one.
  EXPECT_EQ(rounded<double>(1 + 0x1p-51, -0x1p-53, 1), 1 + 0x1p-51);
  // Below a power of two the gap halves: 2 - 2^-53 is the midpoint of 2 - 2^-52 and 2.
  EXPECT_EQ(rounded<double>(2, -0x1p-53, 1), 2.0);
  EXPECT_EQ(rounded<double>(-2, 0x1p-53, 1), -2.0);
  EXPECT_EQ(rounded<double>(2, -0x1p-53, -1), -2.0);
}

TEST(RoundedQuotient, FloatAvoidsDoubleRounding) {
  // 1 + 2^-24 is a float midpoint: ties to the even 1.
  EXPECT_EQ(rounded<float>(1 + 0x1p-24, 0, 1), 1.0f);
  // Just above it the double quotient still rounds to the midpoint; float must go up.
  EXPECT_EQ(rounded<float>(1 + 0x1p-24, 0x1p-80, 1), 1 + 0x1p-23f);
  EXPECT_EQ(rounded<float>(1 + 0x1p-24, -0x1p-80, 1), 1.0f);
  // A division whose exact quotient lands on a float midpoint.
  const double n = 3 * (1 + 0x1p-24);
  EXPECT_EQ(rounded<float>(n, 0, 3), 1.0f);
  // Float subnormal results.
  EXPECT_EQ(rounded<float>(0x1p-150, 0, 1), 0.0f);              // midpoint of 0 and 2^-149
  EXPECT_EQ(rounded<float>(0x1p-150, 0x1p-203, 1), 0x1p-149f);
  EXPECT_EQ(rounded<float>(0x1.8p-149, 0, 1), 0x1p-148f);       // tie between odd and even
}

TEST(RoundedQuotient, DoubleSubnormalAndHugeQuotients) {
  EXPECT_EQ(rounded<double>(0x1p-1000, 0x1p-1060, 0x1p80), 0.0);   // below half of 2^-1074
  EXPECT_EQ(rounded<double>(0x1p-74, 0, 0x1p1000), 0x1p-1074);
  EXPECT_EQ(rounded<double>(0x1p-75, 0x1p-130, 0x1p1000), 0x1p-1074);  // just above half
  EXPECT_EQ(rounded<double>(0x1p-75, 0, 0x1p1000), 0.0);               // half: even is 0
  EXPECT_EQ(rounded<double>(0x1p1000, 0x1p940, 0x1p-20), 0x1p1020);
}

TEST(RoundedQuotient, DoubleCorrectionUsesTheLowPart) {
  // n.hi / d alone rounds to the neighbour: the low part moves n / d across a midpoint.
  // Found by a seeded search over numerators n = hi + lo near a midpoint times d, checked in
  // rationals.
  EXPECT_EQ(rounded<double>(0x1.74eb08cd77848p+3, 0x1.d2bdef0fd1a43p-51, 0x1.cb91ce3618240p+0),
            0x1.9f767c482c9b1p+2);
  EXPECT_EQ(rounded<double>(0x1.93e961db3e43fp-11, -0x1.0000000000002p-65, 0x1.8p-1),
            0x1.0d46413cd42d4p-10);
  EXPECT_EQ(rounded<double>(0x1.d3396803975c3p-4, -0x1.0000000000002p-58, 0x1.8p-1),
            0x1.377b9aad0f92cp-3);
}

TEST(RoundedQuotient, DoubleCorrectionFallsBackNearMidpoints) {
  // n / d a few units of lo's last place from a midpoint: the corrected sum q0 + c, off by
  // its own rounding errors, lands on the wrong side, so only the exact search is right.
  PathCounts counts;
  const auto rounded_counted = [&](double hi, double lo, double d) {
    return round_quotient<double>({hi, lo}, d, 1 / d, counts);
  };
  EXPECT_EQ(rounded_counted(0x1.19e8772bf1648p-15, 0x1.0000000000001p-71, 0x1.4p+0), 0x1.c30d8b79823a7p-16);
  EXPECT_EQ(rounded_counted(0x1.c5c2c1bd2ab69p-9, 0x1.ffffffffffffep-64, 0x1.8p-1), 0x1.2e81d67e1c79bp-8);
  EXPECT_EQ(rounded_counted(0x1.46e7080e7295cp+8, 0x1.7ffffffffffffp-46, 0x1.4p+2), 0x1.0585a00b8ede3p+6);
  EXPECT_EQ(counts.rounding_fallbacks, 3u);
}

TEST(RoundedQuotient, DoubleCorrectionDistrustsPowersOfTwo) {
  // n / d a hair (about 2^-107) below 1 - 2^-54, the midpoint under 1, where the gap halves;
  // fl(1 / d) < 1 / d pulls the computed q0 + c onto that midpoint, which ties to 1. Only the
  // exact search gives 1 - 2^-53. Numerators b - o with b = d a half-integer or an integer just
  // below 2^21 and o = nextUp(b 2^-54) (oracle/cases/rounding_below_powers_of_two.txt, checked
  // in rationals).
  PathCounts counts;
  const auto rounded_counted = [&](double b) {
    const double o = std::nextafter(b * 0x1p-54, 1.0);
    return round_quotient<double>(two_sum(b, -o), b, 1 / b, counts);
  };
  EXPECT_EQ(rounded_counted(0x1.feb3b8p+20), 0x1.fffffffffffffp-1);
  EXPECT_EQ(rounded_counted(0x1.f55ff8p+20), 0x1.fffffffffffffp-1);
  EXPECT_EQ(rounded_counted(0x1.fa812p+20), 0x1.fffffffffffffp-1);
  EXPECT_EQ(counts.rounding_fallbacks, 3u);
}

TEST(RoundedQuotient, FloatUsesTheLowPartForAnyDivisor) {
  // d is any double: here hi / d and n / d lie on either side of a float midpoint M, and
  // RN53(hi / d) is not M, so a float path that ignored lo would round the wrong way. (With d
  // a float, as in a float ray, M d has at most 49 bits and lies on hi's lattice, so hi / d
  // != M is at least ulp(hi) / |d| > |lo / d| from M and lo could not move n / d across.)
  // Found by a seeded search (seed 27) over M in [1, 2), d in [2 / M, 2), hi = RN(M d) and
  // lo = ulp(hi) / 2 on the side that crosses M; checked in rationals.
  EXPECT_EQ(rounded<float>(0x1.26632975cef9ep+1, 0x1p-52, 0x1.7e45bc51e29a1p+0), 0x1.8a4a56p+0f);
  EXPECT_EQ(rounded<float>(0x1.2f980618da433p+1, 0x1p-52, 0x1.50241d7467f38p+0), 0x1.ce6cdp+0f);
  EXPECT_EQ(rounded<float>(-0x1.50c7d955bdc5fp+1, -0x1p-52, 0x1.5f6e0f03ee78dp+0), -0x1.eaa84ep+0f);
}

template <class T>
void compare_paths_on_random_quotients(unsigned seed, double fast_share_at_least) {
  std::printf("seed %u\n", seed);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> magnitude(-30, 30);
  PathCounts counts;
  const int trials = 200000;
  for (int i = 0; i < trials; ++i) {
    // Numerators as the traversal makes them: a half-integer boundary minus an origin.
    const double boundary = std::ldexp(std::round(unit(random) * 4096), -1);
    double origin = std::ldexp(unit(random), magnitude(random) / 3);
    double d = std::ldexp(unit(random), magnitude(random));
    if (std::is_same_v<T, float>) {
      origin = static_cast<float>(origin);
      d = static_cast<float>(d);
    }
    if (d == 0) continue;
    const TwoTerm n = two_sum(boundary, -origin);
    if (!(std::fabs(n.hi / d) < std::numeric_limits<T>::max() / 2)) continue;
    const T fast = round_quotient<T>(n, d, 1 / d, counts);
    const T slow = round_quotient_exactly<T>(n, d);
    if (fast != slow) {
      std::printf("FAIL n = %a + %a, d = %a: fast %a, exact %a\n", n.hi, n.lo, d, double(fast), double(slow));
      ADD_FAILURE() << "seed " << seed << " trial " << i;
      return;
    }
  }
  const double fast_share = 1.0 - double(counts.rounding_fallbacks) / double(counts.roundings);
  std::printf("%llu roundings, %llu fallbacks\n", (unsigned long long)counts.roundings,
              (unsigned long long)counts.rounding_fallbacks);
  EXPECT_GE(fast_share, fast_share_at_least);
}

TEST(RoundedQuotient, DoubleFastPathsAgreeWithExactSearch) {
  compare_paths_on_random_quotients<double>(7001, 0.99);
}

TEST(RoundedQuotient, FloatFastPathsAgreeWithExactSearch) {
  compare_paths_on_random_quotients<float>(7002, 0.99);
}

TEST(RoundedQuotient, FallbackRunsOnMidpoints) {
  PathCounts counts;
  round_quotient<float>({1 + 0x1p-24, 0}, 1, 1, counts);
  round_quotient<double>({0x1p-1000, 0x1p-1060}, 0x1p80, 0x1p-80, counts);
  EXPECT_EQ(counts.roundings, 2u);
  EXPECT_EQ(counts.rounding_fallbacks, 2u);
}

}  // namespace
}  // namespace celldda::exact
