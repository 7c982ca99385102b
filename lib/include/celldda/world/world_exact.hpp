// The exact decisions of a world-space traversal (contract section 10): along axis a, the
// index-space boundary m (a multiple of 1/2: m = k - h for the lower face of index k) lies at
// the world coordinate W(m) = T + s m, and the ray meets it at t = N / d, N = T + s m - o. No
// boundary is rounded: N is held as the exact sum offset + s m of the exact pair
// offset = T - o (two_sum) and the exact pair s m (two_product, exact in AxisMap's range), so
// every decision is a sign of a sum of products of two doubles, which the exact accumulator
// takes; floating-point filters with derived error bounds answer first.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/ieee.hpp"
#include "celldda/exact/index_search.hpp"
#include "celldda/exact/location.hpp"
#include "celldda/exact/path_counts.hpp"
#include "celldda/exact/rounded_quotient.hpp"
#include "celldda/world/axis_map.hpp"

namespace celldda::world {

/// One axis of a world-space ray and its map, in double (a float ray widened exactly).
struct WorldAxis {
  double origin = 0;
  double direction = 0;
  double translation = 0;
  double scale = 1;
  exact::TwoTerm offset{0, 0};  ///< translation - origin, exactly (two_sum cannot overflow here)

  static WorldAxis of(double origin, double direction, double translation, double scale) {
    return {origin, direction, translation, scale, exact::two_sum(translation, -origin)};
  }

  /// The sign with which the index-space coordinate moves: sign(d) sign(s).
  int index_direction() const {
    if (direction == 0) return 0;
    return (direction > 0) == (scale > 0) ? 1 : -1;
  }
};

namespace detail {

inline int sign_of(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

// a + b exactly for |a| >= |b| or a == 0 (Dekker's Fast2Sum), in canonical form.
inline exact::TwoTerm fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// x + y for canonical pairs, as a canonical pair within 3u^2 / (1 - 4u) of the exact sum
// relative to it, u = 2^-53 (Joldes, Muller, Popescu 2017, AccurateDWPlusDW, Algorithm 6). Only
// additions: a sum that underflows is exact, so the bound holds without an absolute term.
inline exact::TwoTerm add_pairs(exact::TwoTerm x, exact::TwoTerm y) {
  const exact::TwoTerm s = exact::two_sum(x.hi, y.hi);
  const exact::TwoTerm t = exact::two_sum(x.lo, y.lo);
  const exact::TwoTerm v = fast_two_sum(s.hi, s.lo + t.hi);
  return fast_two_sum(v.hi, t.lo + v.lo);
}

// Adds N = offset + s m, times 2^scale, to the accumulator.
inline void add_numerator(exact::ExactAccumulator& sum, const WorldAxis& axis, double m,
                          int scale = 0) {
  sum.add(axis.offset.hi, scale);
  sum.add(axis.offset.lo, scale);
  sum.add_product(axis.scale, m, scale);
}

// Adds N * f = (offset + s m) f: s m is split exactly so that each term is a product of two.
inline void add_numerator_times(exact::ExactAccumulator& sum, const WorldAxis& axis, double m,
                                double f) {
  const exact::TwoTerm p = exact::two_product(axis.scale, m);
  sum.add_product(axis.offset.hi, f);
  sum.add_product(axis.offset.lo, f);
  sum.add_product(p.hi, f);
  sum.add_product(p.lo, f);
}

// sign(N / d - q - gap / 2) = sign(d) sign(2N - 2 q d - gap d), exactly.
inline int side_of_midpoint(const WorldAxis& axis, double m, double q, double gap) {
  exact::ExactAccumulator sum;
  add_numerator(sum, axis, m, 1);
  sum.add_product(-q, axis.direction, 1);
  sum.add_product(-gap, axis.direction);
  return axis.direction > 0 ? sum.sign() : -sum.sign();
}

}  // namespace detail

/// N as a canonical pair within 3u^2 / (1 - 4u) of it (relative), u = 2^-53: the filters' input.
inline exact::TwoTerm approximate_numerator(const WorldAxis& axis, double m) {
  return detail::add_pairs(axis.offset, exact::two_product(axis.scale, m));
}

/// RN_T(N / d) by exact midpoint comparisons alone (round_quotient_exactly's search, on the
/// four-term numerator). |N / d| must not exceed T's largest finite value.
template <class T>
CELLDDA_COLD T round_crossing_exactly(const WorldAxis& axis, double m) {
  constexpr T largest = std::numeric_limits<T>::max();
  const double estimate = approximate_numerator(axis, m).hi / axis.direction;
  T q = std::fabs(estimate) >= largest ? std::copysign(largest, static_cast<T>(estimate))
                                       : static_cast<T>(estimate);
  // Each move goes toward N / d and the answer is a few ulps away, so this ends.
  for (;;) {
    if (q != largest) {
      const T up = exact::next_up(q);
      const int above = detail::side_of_midpoint(axis, m, q, static_cast<double>(up) - q);
      if (above > 0) { q = up; continue; }
      if (above == 0) return exact::has_even_significand(q) ? q : up;
    }
    if (q != -largest) {
      const T down = exact::next_down(q);
      const int below = detail::side_of_midpoint(axis, m, q, static_cast<double>(down) - q);
      if (below < 0) { q = down; continue; }
      if (below == 0) return exact::has_even_significand(q) ? q : down;
    }
    return q;
  }
}

/// The time at which the ray meets world boundary W(m), correctly rounded to T: RN_T(N / d).
/// `inverse_d` is fl(1 / d). N / d must be finite in T.
///
/// Filter: n = approximate_numerator() is within 3.01 u^2 |N| of N. When
/// round_quotient_corrected proves s = RN(n / d), n / d lies within (1/2 - 2^-46) g of s on
/// either side, g the gap from s to its neighbour there (its bound), and |n / d| <= (2^53 + 1)
/// g for either gap, so |N / d - s| < (1/2 - 2^-46 + 3.02 * 2^-53) g < g / 2: s = RN(N / d).
/// For float, RN_float(s) = RN_float(N / d) unless s is a float midpoint (exact_dda's
/// argument: every float midpoint is a double, and rounding to double is monotone); subnormals
/// go exact too.
template <class T>
CELLDDA_HOT_INLINE T round_crossing(const WorldAxis& axis, double m, double inverse_d,
                                    exact::PathCounts& counts) {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "T is float or double");
  ++counts.roundings;
  const exact::TwoTerm n = approximate_numerator(axis, m);
  const double d = axis.direction;
  const double s = exact::detail::round_quotient_corrected(n, d, inverse_d, n.hi / d);
  if constexpr (std::is_same_v<T, double>) {
    if (s != 0) return s;
  } else {
    if (s != 0 && !exact::detail::is_float_midpoint_or_subnormal(s)) return static_cast<float>(s);
  }
  ++counts.rounding_fallbacks;
  return round_crossing_exactly<T>(axis, m);
}

/// sign(t_x - t_y) for the crossings t_x = N_x / d_a of W_a(m_x) and t_y = N_y / d_b of
/// W_b(m_y): sign(d_a d_b) sign(N_x d_b - N_y d_a), in the exact accumulator.
CELLDDA_COLD inline int compare_crossings(const WorldAxis& a, double m_x, const WorldAxis& b,
                                          double m_y) {
  exact::ExactAccumulator sum;
  detail::add_numerator_times(sum, a, m_x, b.direction);
  detail::add_numerator_times(sum, b, m_y, -a.direction);
  return detail::sign_of(a.direction) * detail::sign_of(b.direction) * sum.sign();
}

/// sign(t_x - v) for the crossing t_x = N / d of W(m) and a finite value v:
/// sign(d) sign(N - v d), in the exact accumulator.
CELLDDA_COLD inline int compare_crossing_value(const WorldAxis& axis, double m, double v) {
  exact::ExactAccumulator sum;
  detail::add_numerator(sum, axis, m);
  sum.add_product(-v, axis.direction);
  return detail::sign_of(axis.direction) * sum.sign();
}

namespace detail {

CELLDDA_COLD inline int point_minus_boundary_exactly(const WorldAxis& axis, double t, double w,
                                                     exact::PathCounts& counts) {
  ++counts.location_fallbacks;
  exact::ExactAccumulator sum;
  sum.add(axis.origin);
  sum.add_product(t, axis.direction);
  sum.add(-axis.translation);
  sum.add_product(-axis.scale, w);
  return sum.sign();
}

}  // namespace detail

/// The exact sign of (o + t d) - W(w) for a finite t.
///
/// Filter: x = fma(t, d, o) and y = fma(s, w, T) are each within 2^-53 |.| + 2^-1075 of their
/// exact values, so the exact difference is (x - y) plus at most B = 2^-53 (|x| + |y|) +
/// 2^-1074. slack = fl(fl(|x| + |y|) 2^-51 + 2^-1072) >= B despite its own roundings and an
/// underflow in the product (a factor 4 (1 - u)^2 >= 1 on the first term, 7 (1 - u) 2^-1075 >=
/// 2^-1074 on the second), and slack is a double, so fl(x - y) > slack proves the difference
/// positive by monotone rounding, and symmetrically. An inf or NaN fails both tests.
inline int point_minus_boundary(const WorldAxis& axis, double t, double w,
                                exact::PathCounts& counts) {
  const double x = std::fma(t, axis.direction, axis.origin);
  const double y = std::fma(axis.scale, w, axis.translation);
  const double slack = (std::fabs(x) + std::fabs(y)) * 0x1p-51 + 0x1p-1072;
  const double gap = x - y;
  if (gap > slack) return 1;
  if (gap < -slack) return -1;
  return detail::point_minus_boundary_exactly(axis, t, w, counts);
}

/// The voxel index at the finite t, exactly: the k with W(k - h) <= o + t d < W(k + 1 - h) for
/// a positive scale (the reverse order for a negative one: u, not x, is half-open), or none
/// when k lies outside int32.
inline exact::Located locate(const WorldAxis& axis, double t, double h, exact::PathCounts& counts) {
  ++counts.locations;
  constexpr std::int64_t lowest = std::numeric_limits<std::int32_t>::min();
  constexpr std::int64_t highest = std::numeric_limits<std::int32_t>::max();
  const int orientation = axis.scale > 0 ? 1 : -1;
  // u(x) >= k - h, with u the exact index-space coordinate.
  const auto holds = [&](std::int64_t k) {
    return orientation * point_minus_boundary(axis, t, static_cast<double>(k) - h, counts) >= 0;
  };
  if (!holds(lowest) || holds(highest + 1)) return {false, 0};
  const double x = std::fma(t, axis.direction, axis.origin);
  const double u = (x - axis.translation) / axis.scale;
  return {true, exact::largest_holding(lowest, highest + 1, exact::index_guess(u, h), holds)};
}

}  // namespace celldda::world
