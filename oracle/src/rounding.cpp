// Round-to-nearest-even of a rational, done in integers: find the binary exponent, scale the
// rational so that its integer part has the format's precision, and let the remainder decide.
#include "celldda_oracle/rounding.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <gmpxx.h>

namespace celldda::oracle {
namespace {

static_assert(std::is_same_v<CGAL::Exact_rational, mpq_class>,
              "the oracle works on GMP's mpq_class; configure CGAL with GMPXX");

/// floor(log2(n / d)) for positive integers n and d.
long binary_exponent(const mpz_class& n, const mpz_class& d) {
  long e = static_cast<long>(mpz_sizeinbase(n.get_mpz_t(), 2)) -
           static_cast<long>(mpz_sizeinbase(d.get_mpz_t(), 2));
  // Now 2^(e-1) < n/d < 2^(e+1); one comparison with 2^e settles it.
  mpz_class lhs = n;
  mpz_class rhs = d;
  if (e >= 0) {
    rhs <<= static_cast<mp_bitcnt_t>(e);
  } else {
    lhs <<= static_cast<mp_bitcnt_t>(-e);
  }
  return lhs < rhs ? e - 1 : e;
}

/// `value` rounded to nearest-even in the IEEE binary format of T (float or double).
template <class T>
T round_to(const mpq_class& value) {
  using limits = std::numeric_limits<T>;
  const int sign = sgn(value);
  if (sign == 0) return T(0);
  constexpr long precision = limits::digits;            // 53 or 24, the hidden bit included
  constexpr long min_exponent = limits::min_exponent - 1;  // of the smallest normal: -1022, -126
  constexpr long max_exponent = limits::max_exponent - 1;  // of the largest finite: 1023, 127

  const mpz_class n = abs(value.get_num());
  const mpz_class& d = value.get_den();
  const long e = binary_exponent(n, d);
  if (e > max_exponent) return sign > 0 ? limits::infinity() : -limits::infinity();
  // Below half the smallest subnormal, 2^(min_exponent - precision), everything rounds to 0.
  if (e < min_exponent - precision) return sign > 0 ? T(0) : -T(0);

  // The place value of the last kept bit; subnormals keep fewer bits, not a smaller place.
  const long quantum = (e > min_exponent ? e : min_exponent) - (precision - 1);
  mpz_class scaled_n = n;
  mpz_class scaled_d = d;
  if (quantum >= 0) {
    scaled_d <<= static_cast<mp_bitcnt_t>(quantum);
  } else {
    scaled_n <<= static_cast<mp_bitcnt_t>(-quantum);
  }
  mpz_class mantissa;
  mpz_class remainder;
  mpz_tdiv_qr(mantissa.get_mpz_t(), remainder.get_mpz_t(), scaled_n.get_mpz_t(),
              scaled_d.get_mpz_t());
  remainder <<= 1;
  const int against_half = cmp(remainder, scaled_d);
  if (against_half > 0 || (against_half == 0 && mpz_odd_p(mantissa.get_mpz_t()))) ++mantissa;

  // mantissa <= 2^precision is exact in T, and so is mantissa * 2^quantum unless it overflows,
  // where ldexp gives infinity, which is what round-to-nearest gives there too.
  const T magnitude = std::ldexp(static_cast<T>(mpz_get_ui(mantissa.get_mpz_t())),
                                 static_cast<int>(quantum));
  return sign > 0 ? magnitude : -magnitude;
}

}  // namespace

double round_to_double(const CGAL::Exact_rational& value) { return round_to<double>(value); }

float round_to_float(const CGAL::Exact_rational& value) { return round_to<float>(value); }

}  // namespace celldda::oracle
