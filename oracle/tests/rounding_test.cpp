// round_to_double and round_to_float against values whose correct rounding is known:
// IEEE arithmetic (fma rounds a*b + c once), hand-placed midpoints, both ends of the range.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <gmpxx.h>
#include <gtest/gtest.h>

#include "celldda_oracle/rounding.hpp"

namespace {

using celldda::oracle::round_to_double;
using celldda::oracle::round_to_float;

/// 2^e as an exact rational, for any e.
mpq_class power_of_two(long e) {
  mpq_class result(1);
  if (e >= 0) {
    mpq_mul_2exp(result.get_mpq_t(), result.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  } else {
    mpq_div_2exp(result.get_mpq_t(), result.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  }
  return result;
}

/// The exact midpoint of two finite values.
template <class T>
mpq_class midpoint(T a, T b) {
  return (mpq_class(static_cast<double>(a)) + mpq_class(static_cast<double>(b))) / 2;
}

/// Bitwise equality, so that -0 and +0 differ.
template <class T>
bool same_bits(T a, T b) {
  return std::signbit(a) == std::signbit(b) && (a == b || (std::isnan(a) && std::isnan(b)));
}

TEST(Rounding, ExactValuesAreReturnedUnchanged) {
  for (double x : {0.0, 1.0, -1.0, 0.1, -3.5, 1e300, -1e-300, 4.9e-324,
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::min()}) {
    EXPECT_TRUE(same_bits(round_to_double(mpq_class(x)), x)) << x;
  }
  for (float x : {0.0f, 1.0f, -0.1f, 3.4e38f, 1.4e-45f, -1.17549435e-38f}) {
    EXPECT_TRUE(same_bits(round_to_float(mpq_class(static_cast<double>(x))), x)) << x;
  }
}

TEST(Rounding, ZeroIsPositive) {
  EXPECT_TRUE(same_bits(round_to_double(mpq_class(0)), 0.0));
  EXPECT_TRUE(same_bits(round_to_float(mpq_class(0)), 0.0f));
}

TEST(Rounding, SmallFractionsMatchIeeeDivision) {
  for (int p = -50; p <= 50; ++p) {
    for (int q = 1; q <= 50; ++q) {
      EXPECT_EQ(round_to_double(mpq_class(p, q)), double(p) / double(q)) << p << '/' << q;
      EXPECT_EQ(round_to_float(mpq_class(p, q)), float(p) / float(q)) << p << '/' << q;
    }
  }
}

// std::fma rounds the exact a*b + c once, to nearest-even, subnormals included: a reference
// for rationals with long numerators, at every scale.
TEST(Rounding, ExactMultiplyAddMatchesFma) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> scale(-1100, 1000);
  std::uniform_int_distribution<int> float_scale(-160, 120);
  for (int i = 0; i < 200000; ++i) {
    const double a = std::ldexp(unit(rng), scale(rng) / 2);
    const double b = std::ldexp(unit(rng), scale(rng) / 2);
    const double c = std::ldexp(unit(rng), scale(rng));
    const mpq_class exact = mpq_class(a) * mpq_class(b) + mpq_class(c);
    ASSERT_TRUE(same_bits(round_to_double(exact), std::fma(a, b, c)) || exact == 0)
        << std::hexfloat << a << ' ' << b << ' ' << c;

    const float fa = std::ldexp(static_cast<float>(unit(rng)), float_scale(rng) / 2);
    const float fb = std::ldexp(static_cast<float>(unit(rng)), float_scale(rng) / 2);
    const float fc = std::ldexp(static_cast<float>(unit(rng)), float_scale(rng));
    const mpq_class exact_f = mpq_class(double(fa)) * mpq_class(double(fb)) + mpq_class(double(fc));
    ASSERT_TRUE(same_bits(round_to_float(exact_f), std::fma(fa, fb, fc)) || exact_f == 0)
        << std::hexfloat << fa << ' ' << fb << ' ' << fc;
  }
}

TEST(Rounding, MidpointsGoToEven) {
  // 1 and 1 + 2^-52: 1 is even. 1 + 2^-52 and 1 + 2^-51: the second is even.
  const double one = 1.0;
  const double next = std::nextafter(one, 2.0);
  const double after = std::nextafter(next, 2.0);
  EXPECT_EQ(round_to_double(midpoint(one, next)), one);
  EXPECT_EQ(round_to_double(midpoint(next, after)), after);
  EXPECT_EQ(round_to_double(-midpoint(next, after)), -after);
  // Just off a midpoint, the nearer side wins.
  EXPECT_EQ(round_to_double(midpoint(one, next) + power_of_two(-200)), next);
  EXPECT_EQ(round_to_double(midpoint(next, after) - power_of_two(-200)), next);

  const float fone = 1.0f;
  const float fnext = std::nextafter(fone, 2.0f);
  const float fafter = std::nextafter(fnext, 2.0f);
  EXPECT_EQ(round_to_float(midpoint(fone, fnext)), fone);
  EXPECT_EQ(round_to_float(midpoint(fnext, fafter)), fafter);
}

TEST(Rounding, RandomMidpointsGoToEven) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 20000; ++i) {
    double x;
    const std::uint64_t pattern = bits(rng) >> 1;  // positive
    std::memcpy(&x, &pattern, sizeof x);
    if (!(x < std::numeric_limits<double>::max())) continue;  // inf, NaN or max
    const double y = std::nextafter(x, std::numeric_limits<double>::infinity());
    std::uint64_t x_bits;
    std::memcpy(&x_bits, &x, sizeof x);
    const double even = (x_bits & 1) == 0 ? x : y;
    ASSERT_EQ(round_to_double(midpoint(x, y)), even) << std::hexfloat << x;
  }
}

TEST(Rounding, Subnormals) {
  const double tiny = std::numeric_limits<double>::denorm_min();  // 2^-1074
  EXPECT_EQ(round_to_double(power_of_two(-1074)), tiny);
  EXPECT_EQ(round_to_double(power_of_two(-1074) * 5), 5 * tiny);
  // Half the smallest subnormal is a tie between 0 (even) and 2^-1074.
  EXPECT_TRUE(same_bits(round_to_double(power_of_two(-1075)), 0.0));
  EXPECT_TRUE(same_bits(round_to_double(-power_of_two(-1075)), -0.0));
  EXPECT_EQ(round_to_double(power_of_two(-1075) + power_of_two(-1200)), tiny);
  EXPECT_EQ(round_to_double(power_of_two(-1075) * 3), 2 * tiny);  // 1.5 ulp: tie to 2
  EXPECT_EQ(round_to_double(power_of_two(-1075) * 5), 2 * tiny);  // 2.5 ulp: tie to 2
  EXPECT_TRUE(same_bits(round_to_double(power_of_two(-5000)), 0.0));
  EXPECT_EQ(round_to_double(mpq_class(16, 3) * power_of_two(-1074)), 5 * tiny);
  // Between the largest subnormal (odd) and the smallest normal (even): a tie goes up.
  const double smallest_normal = std::numeric_limits<double>::min();
  const double largest_subnormal = std::nextafter(smallest_normal, 0.0);
  EXPECT_EQ(round_to_double(midpoint(largest_subnormal, smallest_normal)), smallest_normal);

  const float ftiny = std::numeric_limits<float>::denorm_min();  // 2^-149
  EXPECT_EQ(round_to_float(power_of_two(-149)), ftiny);
  EXPECT_TRUE(same_bits(round_to_float(power_of_two(-150)), 0.0f));
  EXPECT_EQ(round_to_float(power_of_two(-150) * 3), 2 * ftiny);
  EXPECT_EQ(round_to_float(power_of_two(-150) + power_of_two(-400)), ftiny);
  // A value that is a normal double but a subnormal float.
  EXPECT_EQ(round_to_float(mpq_class(512, 3) * power_of_two(-149)), 171 * ftiny);
}

TEST(Rounding, Overflow) {
  const double max = std::numeric_limits<double>::max();
  const mpq_class half_ulp_above = mpq_class(max) + power_of_two(970);  // ulp(max) = 2^971
  EXPECT_EQ(round_to_double(half_ulp_above), std::numeric_limits<double>::infinity());
  EXPECT_EQ(round_to_double(-half_ulp_above), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(round_to_double(half_ulp_above - 1), max);
  EXPECT_EQ(round_to_double(power_of_two(5000)), std::numeric_limits<double>::infinity());

  const float fmax = std::numeric_limits<float>::max();
  const mpq_class fhalf_ulp_above = mpq_class(double(fmax)) + power_of_two(103);
  EXPECT_EQ(round_to_float(fhalf_ulp_above), std::numeric_limits<float>::infinity());
  EXPECT_EQ(round_to_float(fhalf_ulp_above - 1), fmax);
  // A finite double far beyond float.
  EXPECT_EQ(round_to_float(mpq_class(1e300)), std::numeric_limits<float>::infinity());
}

// Rounding to double first and then to float is wrong when the double lands exactly on a
// float midpoint: round_to_float must round the rational once.
TEST(Rounding, FloatIsNotRoundedThroughDouble) {
  const mpq_class one_and_half_float_ulp = 1 + power_of_two(-24);  // between 1 and 1 + 2^-23
  const mpq_class just_above = one_and_half_float_ulp + power_of_two(-80);
  ASSERT_EQ(round_to_double(just_above), 1 + std::ldexp(1.0, -24));     // the midpoint
  ASSERT_EQ(static_cast<float>(round_to_double(just_above)), 1.0f);     // tie to even: wrong
  EXPECT_EQ(round_to_float(just_above), 1.0f + std::ldexp(1.0f, -23));  // above: up

  const mpq_class odd_midpoint = 1 + 3 * power_of_two(-24);  // between 1+2^-23 and 1+2^-22
  const mpq_class just_below = odd_midpoint - power_of_two(-80);
  ASSERT_EQ(static_cast<float>(round_to_double(just_below)), 1.0f + std::ldexp(1.0f, -22));
  EXPECT_EQ(round_to_float(just_below), 1.0f + std::ldexp(1.0f, -23));  // below: down
}

}  // namespace
