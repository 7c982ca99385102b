// Crossing times correctly rounded: RN_T(n / d) for an exact numerator n = hi + lo (the
// boundary minus the origin, from two_sum) and a nonzero double d, ties to even.
//
// Three paths, cheapest first (the fast paths are exact, not estimates):
//  1. lo == 0: IEEE division rounds n / d correctly by itself. For float, the double quotient
//     qd = RN53(n / d) rounds to the right float unless qd is a float midpoint: a midpoint
//     strictly between n / d and qd would be a double nearer to n / d than qd.
//  2. double, lo != 0: the remainder of RN(n.hi / d) is exact, so a double-double correction
//     with a proven error bound and a rounding test rounds correctly unless n / d is within
//     about 2^-44 of a gap from a midpoint (round_quotient_corrected).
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
/// E = 4.52 u ulp(q0) < 2^-49 ulp(s) for s = RN(q0 + c) (s is within two ulps of q0, so
/// ulp(q0) <= 2 ulp(s)). FastTwoSum gives z = q0 + c - s exactly.
///
/// The rounding test: s = RN(n / d) when RN(s + RN(z e)) = s, with e = 1 + 2^-44. Let g be the
/// gap from s to its neighbour on z's side (ulp(s), or half of it from a power of two towards
/// zero), so E < 2^-48 g. The test passing means |RN(z e)| <= g / 2, hence |z| <= g / (2 e
/// (1 - u)) with e (1 - u) > 1 + 0.99 2^-44, and |n / d - s| <= |z| + E < (1/2 - 2^-46) g on
/// that side; on the other, |n / d - s| <= E. So n / d lies inside s's rounding interval, at
/// least 2^-46 of a gap from either end (world/world_exact.hpp relies on that margin), and
/// rounds to s. Three operations, and powers of two need no exception: the test rounds with
/// s's own gaps. If z e underflows, |z| < 2^-1022 is far below g (|s| >= 2^-961 by the range
/// below) and the conclusion holds.
///
/// Contracted into fma (a consumer's -ffp-contract=fast), s and z are formed from the exact
/// product fl(r + n.lo) fl(1 / d): c's error shrinks, z gains one rounding (below 2^-54 ulp(s)),
/// E stays below 2^-49 ulp(s), and the test, as RN(s + z e) = s, holds by the same argument.
///
/// Not outside |n.hi|, |q0| in [2^-960, 2^1021), where r and c could underflow or s overflow.
/// The test fails with a probability near 2^-44; a NaN or inf from 1/d fails it too.
CELLDDA_HOT_INLINE double round_quotient_corrected(TwoTerm n, double d, double inverse_d, double q0) {
  const double r = std::fma(-q0, d, n.hi);
  const double correction = (r + n.lo) * inverse_d;
  const double s = q0 + correction;
  const double z = correction - (s - q0);
  // |n.hi| and |q0| in [2^-960, 2^1021): biased exponents 63 .. 2043, one unsigned compare each.
  const auto exponent_in_range = [](double x) {
    return ((to_bits(x) >> 52 & 0x7ff) - 63u) < 2044u - 63u;
  };
  const bool in_range = exponent_in_range(n.hi) && exponent_in_range(q0);
  constexpr double widening = 1 + 0x1p-44;
  const bool proven = s + z * widening == s;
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
