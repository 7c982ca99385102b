// Crossing times correctly rounded: RN_T(n / d) for an exact numerator n = hi + lo (the
// boundary minus the origin, from two_sum) and a nonzero double d, ties to even.
//
// Three paths, cheapest first (the fast paths are exact, not estimates):
//  1. lo == 0: IEEE division rounds n / d correctly by itself. For float, the double quotient
//     qd = RN53(n / d) rounds to the right float unless qd is a float midpoint: a midpoint
//     strictly between n / d and qd would be a double nearer to n / d than qd.
//  2. double, lo != 0: the remainder of RN(n.hi / d) is exact, so a double-double correction
//     with a proven error bound rounds correctly unless n / d is within 2^-48 ulp of a
//     midpoint (round_quotient_corrected).
//  3. Otherwise (underflow range, a float midpoint or subnormal, exact midpoint ties) the
//     midpoints are compared with n / d in the exact accumulator.
#pragma once

#include <cmath>
#include <limits>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/ieee.hpp"
#include "celldda/exact/path_counts.hpp"

namespace celldda::exact {

/// The exact side of n / d against the midpoint q + gap / 2 (gap = the signed distance from
/// q to a neighbour): sign(n / d - q - gap / 2) = sign(d) * sign(2n - 2 q d - gap d).
inline int side_of_midpoint(TwoTerm n, double d, double q, double gap) {
  ExactAccumulator sum;
  sum.add(n.hi, 1);
  sum.add(n.lo, 1);
  sum.add_product(-q, d, 1);
  sum.add_product(-gap, d);
  return d > 0 ? sum.sign() : -sum.sign();
}

/// RN_T(n / d) by exact midpoint comparisons alone. |n / d| must not exceed T's largest
/// finite value (a crossing inside [t0, t1] does not).
template <class T>
CELLDDA_COLD T round_quotient_exactly(TwoTerm n, double d) {
  constexpr T largest = std::numeric_limits<T>::max();
  const double estimate = n.hi / d;  // within a few ulps of n / d
  T q = std::fabs(estimate) >= largest ? std::copysign(largest, static_cast<T>(estimate))
                                       : static_cast<T>(estimate);
  // Each move goes toward n / d and the answer is a few ulps away, so this ends.
  for (;;) {
    if (q != largest) {
      const T up = next_up(q);
      const int above = side_of_midpoint(n, d, q, static_cast<double>(up) - q);
      if (above > 0) { q = up; continue; }
      if (above == 0) return has_even_significand(q) ? q : up;
    }
    if (q != -largest) {
      const T down = next_down(q);
      const int below = side_of_midpoint(n, d, q, static_cast<double>(down) - q);
      if (below < 0) { q = down; continue; }
      if (below == 0) return has_even_significand(q) ? q : down;
    }
    return q;
  }
}

namespace detail {

/// Path 2: RN(n / d) in double when n.lo != 0, or 0 when this path cannot prove its answer.
///
/// q0 = RN(n.hi / d) leaves the exact remainder r = n.hi - q0 d (Boldo & Daumas), so
/// n / d = q0 + (r + n.lo) / d exactly. The correction c = fl(fl(r + n.lo) * fl(1 / d)) has
/// relative error below 3.01 u (u = 2^-53, three roundings) and |n / d - q0| <= 1.5 ulp(q0)
/// (|r| <= |d| ulp(q0) / 2, |n.lo| <= ulp(n.hi) / 2 <= |d| ulp(q0)), so q0 + c is n / d within
/// 4.52 u ulp(q0) < 2^-49 ulp(s) for s = RN(q0 + c) (s is within two ulps of q0, so
/// ulp(q0) <= 2 ulp(s)). FastTwoSum gives z = q0 + c - s exactly; s = RN(n / d) when
/// |z| < (1/2 - 2^-48) ulp(s), since then n / d - s = z + error stays inside the half gaps
/// around s. Not for s a power of two, whose lower gap is half as wide, nor outside
/// |n.hi|, |q0| in [2^-960, 2^1021), where r, c and ulp(s) could underflow or overflow.
/// The test fails with a probability near 2^-47; a NaN or inf from 1/d fails it too.
CELLDDA_HOT_INLINE double round_quotient_corrected(TwoTerm n, double d, double inverse_d, double q0) {
  const double r = std::fma(-q0, d, n.hi);
  const double correction = (r + n.lo) * inverse_d;
  const double s = q0 + correction;
  const double z = correction - (s - q0);
  constexpr std::uint64_t exponent_bits = 0x7ff0000000000000u;
  constexpr std::uint64_t fraction_bits = 0x000fffffffffffffu;
  const std::uint64_t s_bits = to_bits(s);
  const double ulp_s = from_bits<double>((s_bits & exponent_bits) - (std::uint64_t{52} << 52));
  // |n.hi| and |q0| in [2^-960, 2^1021): biased exponents 63 .. 2043, one unsigned compare each.
  const auto exponent_in_range = [](double x) {
    return ((to_bits(x) >> 52 & 0x7ff) - 63u) < 2044u - 63u;
  };
  const bool in_range = exponent_in_range(n.hi) && exponent_in_range(q0);
  const bool proven = std::fabs(z) < ulp_s * (0.5 - 0x1p-48) && (s_bits & fraction_bits) != 0;
  return in_range && proven ? s : 0;
}

// A double qd is a float midpoint when, in the float normal range, its 52-bit fraction has
// bit 28 (the first below float's 23) set and nothing below it.
CELLDDA_HOT_INLINE bool is_float_midpoint_or_subnormal(double qd) {
  constexpr std::uint64_t below_float = (std::uint64_t{1} << 29) - 1;
  constexpr std::uint64_t half_float_ulp = std::uint64_t{1} << 28;
  return (to_bits(qd) & below_float) == half_float_ulp || std::fabs(qd) < 0x1p-125;
}

}  // namespace detail

/// RN_T(n / d), counted in `counts`; `inverse_d` is fl(1 / d). n / d must be finite in T (see
/// round_quotient_exactly).
template <class T>
CELLDDA_HOT_INLINE T round_quotient(TwoTerm n, double d, double inverse_d, PathCounts& counts) {
  ++counts.roundings;
  const double q = n.hi / d;
  if constexpr (std::is_same_v<T, double>) {
    if (n.lo == 0) return q;
    const double corrected = detail::round_quotient_corrected(n, d, inverse_d, q);
    if (corrected != 0) return corrected;
  } else {
    static_assert(std::is_same_v<T, float>, "T is float or double");
    (void)inverse_d;
    if (n.lo == 0 && !detail::is_float_midpoint_or_subnormal(q)) return static_cast<float>(q);
  }
  ++counts.rounding_fallbacks;
  return round_quotient_exactly<T>(n, d);
}

}  // namespace celldda::exact
