// Round-to-nearest-even of a rational, done in integers: scale the rational by a power of two
// so that its integer part has the format's precision, and let the remainder decide.
#include "celldda_oracle/rounding.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include <gmpxx.h>

namespace celldda::oracle {
namespace {

static_assert(std::is_same_v<CGAL::Exact_rational, mpq_class>,
              "the oracle works on GMP's mpq_class; configure CGAL with GMPXX");

/// Integers reused from call to call: rounding runs twice per entry, and fresh mpz_class
/// temporaries would cost an allocation each.
struct Scratch {
  mpz_class num;
  mpz_class den;
  mpz_class mantissa;
  mpz_class remainder;
};

void shift_left(mpz_class& value, long bits) {
  mpz_mul_2exp(value.get_mpz_t(), value.get_mpz_t(), static_cast<mp_bitcnt_t>(bits));
}

/// `value` rounded to nearest-even in the IEEE binary format of T (float or double).
template <class T>
T round_to(const mpq_class& value) {
  using limits = std::numeric_limits<T>;
  constexpr long precision = limits::digits;               // 53 or 24, the hidden bit included
  constexpr long min_exponent = limits::min_exponent - 1;  // of the smallest normal: -1022, -126
  constexpr long max_exponent = limits::max_exponent - 1;  // of the largest finite: 1023, 127
  const int sign = sgn(value);
  if (sign == 0) return T(0);
  const auto signed_value = [sign](T magnitude) { return sign > 0 ? magnitude : -magnitude; };

  thread_local Scratch s;
  mpz_abs(s.num.get_mpz_t(), value.get_num_mpz_t());
  s.den = value.get_den();
  // e = floor(log2(num/den)): the bit lengths give it or one more, and after aligning num
  // with den one comparison tells which.
  long e = static_cast<long>(mpz_sizeinbase(s.num.get_mpz_t(), 2)) -
           static_cast<long>(mpz_sizeinbase(s.den.get_mpz_t(), 2));
  if (e >= 0) {
    shift_left(s.den, e);
  } else {
    shift_left(s.num, -e);
  }
  if (s.num < s.den) {
    --e;
    shift_left(s.num, 1);
  }
  // Now num/den = |value| / 2^e, in [1, 2).
  if (e > max_exponent) return signed_value(limits::infinity());
  // Below half the smallest subnormal, 2^(min_exponent - precision), everything rounds to 0.
  if (e < min_exponent - precision) return signed_value(T(0));

  // The place value of the last kept bit; subnormals keep fewer bits, not a smaller place.
  const long quantum = (e > min_exponent ? e : min_exponent) - (precision - 1);
  // |value| / 2^quantum = (num/den) * 2^(e - quantum), and e - quantum >= -1.
  if (e - quantum >= 0) {
    shift_left(s.num, e - quantum);
  } else {
    shift_left(s.den, quantum - e);
  }
  mpz_tdiv_qr(s.mantissa.get_mpz_t(), s.remainder.get_mpz_t(), s.num.get_mpz_t(),
              s.den.get_mpz_t());
  shift_left(s.remainder, 1);
  const int against_half = cmp(s.remainder, s.den);
  if (against_half > 0 || (against_half == 0 && mpz_odd_p(s.mantissa.get_mpz_t()))) {
    ++s.mantissa;
  }
  // mantissa <= 2^precision is exact in T, and so is mantissa * 2^quantum unless it overflows,
  // where ldexp gives infinity, which is what round-to-nearest gives there too.
  return signed_value(
      std::ldexp(static_cast<T>(mpz_get_ui(s.mantissa.get_mpz_t())), static_cast<int>(quantum)));
}

}  // namespace

double round_to_double(const CGAL::Exact_rational& value) { return round_to<double>(value); }

float round_to_float(const CGAL::Exact_rational& value) { return round_to<float>(value); }

}  // namespace celldda::oracle
