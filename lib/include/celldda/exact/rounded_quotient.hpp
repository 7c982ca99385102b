// Crossing times correctly rounded: RN_T(n / d) for an exact numerator n = hi + lo (the
// boundary minus the origin, from two_sum) and a nonzero double d, ties to even.
//
// Three paths, cheapest first (the fast paths are exact, not estimates):
//  1. lo == 0: IEEE division rounds n / d correctly by itself. For float, the double quotient
//     qd = RN53(n / d) rounds to the right float unless qd is a float midpoint: a midpoint
//     strictly between n / d and qd would be a double nearer to n / d than qd.
//  2. double, lo != 0: the remainder r = n.hi - q d of q = RN(n.hi / d) is exact (a correctly
//     rounded quotient has a representable remainder, Boldo & Daumas 2003), so
//     (n / d - q) * d = r + lo exactly, and two_sum compares it with the half gaps to q's
//     neighbours exactly. Stepping to a neighbour costs one Sterbenz subtraction.
//  3. Otherwise (underflow range, a float midpoint, two steps needed) the midpoints are
//     compared with n / d in the exact accumulator.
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
T round_quotient_exactly(TwoTerm n, double d) {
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

// Path 2 for a positive quotient: a = |n.hi|, b = lo with n's sign taken out, c = |d|,
// p = RN(a / c). Returns 0 when this path cannot decide (the caller falls back).
// Ranges: a and p in [2^-960, 2^1020] keep r, the half gaps and p * c clear of underflow and
// overflow (p * c is within a factor 1 +- 2^-52 of a, so its lowest bit is >= 2^-1065).
inline double round_positive_quotient(double a, double b, double c, double p) {
  if (!(a >= 0x1p-960 && a <= 0x1p1020 && p >= 0x1p-960 && p <= 0x1p1020)) return 0;
  const double r = std::fma(-p, c, a);        // a - p c, exact
  const TwoTerm excess = two_sum(r, b);       // (a + b) - p c = (|n / d| - p) * c, exact
  const double up = next_up(p);
  const double down = next_down(p);
  const double half_up = c * ((up - p) * 0.5);      // c times a power of two: exact
  const double half_down = c * ((p - down) * 0.5);
  const int vs_up = compare(excess, {half_up, 0});
  const int vs_down = compare(excess, {-half_down, 0});
  if (vs_up < 0 && vs_down > 0) return p;
  if (vs_up == 0) return has_even_significand(p) ? p : up;
  if (vs_down == 0) return has_even_significand(p) ? p : down;
  // One neighbour over. |excess| <= half_up + |b| <= 3 half_up (|b| <= ulp(a)/2 and
  // c ulp(p) >= ulp(a)/2), so excess.hi -+ 2 half is exact by Sterbenz when the half gap on
  // that side is the one bounding |excess| (not below a power of two).
  if (vs_up > 0) {
    const TwoTerm moved = two_sum(excess.hi - 2 * half_up, excess.lo);
    const double half_next = c * ((next_up(up) - up) * 0.5);
    if (compare(moved, {half_next, 0}) < 0 && compare(moved, {-half_up, 0}) > 0) return up;
  } else if (half_down == half_up) {
    const TwoTerm moved = two_sum(excess.hi + 2 * half_down, excess.lo);
    const double half_next = c * ((down - next_down(down)) * 0.5);
    if (compare(moved, {half_down, 0}) < 0 && compare(moved, {-half_next, 0}) > 0) return down;
  }
  return 0;
}

}  // namespace detail

/// RN_T(n / d), counted in `counts`. n / d must be finite in T (see round_quotient_exactly).
template <class T>
T round_quotient(TwoTerm n, double d, PathCounts& counts) {
  ++counts.roundings;
  const double q = n.hi / d;
  if constexpr (std::is_same_v<T, double>) {
    if (n.lo == 0) return q;
    const bool negative = (n.hi < 0) != (d < 0);
    const double magnitude = detail::round_positive_quotient(
        std::fabs(n.hi), n.hi < 0 ? -n.lo : n.lo, std::fabs(d), std::fabs(q));
    if (magnitude != 0) return negative ? -magnitude : magnitude;
  } else {
    static_assert(std::is_same_v<T, float>, "T is float or double");
    if (n.lo == 0) {
      const float rounded = static_cast<float>(q);
      if (static_cast<double>(rounded) == q) return rounded;
      const float other = q > rounded ? next_up(rounded) : next_down(rounded);
      // The sum of two neighbouring floats is exact in double, and so is halving it.
      if (q != (static_cast<double>(rounded) + other) * 0.5) return rounded;
    }
  }
  ++counts.rounding_fallbacks;
  return round_quotient_exactly<T>(n, d);
}

}  // namespace celldda::exact
