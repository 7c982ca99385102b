// Exact instants along a ray, and where the exact point is at one: what a descent into a block
// entry and an exact clip need. An instant is either a parameter value t or the instant
// t* = (b - o_a) / d_a at which axis a meets the plane x_a = b, taken exactly (never its
// rounded time). Everything here decides exactly; floating-point filters with derived error
// bounds answer first, the exact accumulator when they cannot.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/location.hpp"
#include "celldda/exact/path_counts.hpp"
#include "celldda/exact/rounded_quotient.hpp"
#include "celldda/exact_dda.hpp"
#include "celldda/ray.hpp"
#include "celldda/validate.hpp"

namespace celldda::tree {

/// An instant along a ray, held exactly.
struct Instant {
  int axis = -1;     ///< -1: the parameter `value` itself; 0..2: a crossing of that axis
  double value = 0;  ///< axis < 0: the parameter t (may be infinite); else the boundary b
};

/// Which index a location reports on each axis: the index of the point at the instant (the
/// contract's floor), or the limit of the index just after or just before it.
enum class Side : std::uint8_t { at, after, before };

/// A ray's line in double (a float ray widened exactly) and its convention's offset h: the
/// index-space lattice of TreeDDA.
struct Line {
  std::array<double, 3> origin{};
  std::array<double, 3> direction{};
  double h = 0;  ///< index = floor(x + h): 1/2 for cells, 0 for nodes

  /// The flat iterator's crossings on this lattice.
  template <class T>
  using Crossings = ExactCrossings<T>;

  template <class T>
  ExactCrossings<T> crossings(const Ray<T>& ray) const {
    return ExactCrossings<T>(ray);
  }

  /// The sign with which axis a's index moves along the ray.
  int index_direction(int a) const {
    return direction[a] > 0 ? 1 : direction[a] < 0 ? -1 : 0;
  }

  /// For an axis that does not move: whether its coordinate lies in [lower, upper).
  bool stays_within(int a, double lower, double upper, exact::PathCounts&) const {
    return lower <= origin[a] && origin[a] < upper;
  }

  template <class T>
  static Line of(const Ray<T>& ray, Convention convention) {
    Line line;
    for (int a = 0; a < 3; ++a) {
      line.origin[a] = ray.origin[a];
      line.direction[a] = ray.direction[a];
    }
    line.h = index_offset(convention);
    return line;
  }
};

namespace detail {

inline int sign_of(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

// sign(t* - v) for the crossing (a, b) and a finite value v: sign(d_a) sign(b - o_a - v d_a).
CELLDDA_COLD inline int crossing_minus_value(const Line& line, int a, double b, double v) {
  exact::ExactAccumulator sum;
  sum.add(b);
  sum.add(-line.origin[a]);
  sum.add_product(-v, line.direction[a]);
  return sign_of(line.direction[a]) * sum.sign();
}

// sign(t*_x - t*_y) for crossings (a, b) and (c, e):
// sign(d_a d_c) sign((b - o_a) d_c - (e - o_c) d_a).
CELLDDA_COLD inline int crossing_minus_crossing(const Line& line, int a, double b, int c, double e) {
  exact::ExactAccumulator sum;
  sum.add_product(b, line.direction[c]);
  sum.add_product(-line.origin[a], line.direction[c]);
  sum.add_product(-e, line.direction[a]);
  sum.add_product(line.origin[c], line.direction[a]);
  return sign_of(line.direction[a]) * sign_of(line.direction[c]) * sum.sign();
}

// sign(x_c(t*) - w) for the crossing (a, b) of another axis c:
// sign(d_a) sign((o_c - w) d_a + (b - o_a) d_c), in the exact accumulator.
CELLDDA_COLD inline int crossing_point_minus(const Line& line, int a, double b, int c, double w,
                                             exact::PathCounts& counts) {
  ++counts.location_fallbacks;
  exact::ExactAccumulator sum;
  sum.add_product(line.origin[c], line.direction[a]);
  sum.add_product(-w, line.direction[a]);
  sum.add_product(b, line.direction[c]);
  sum.add_product(-line.origin[a], line.direction[c]);
  return sign_of(line.direction[a]) * sum.sign();
}

// The exact sign of x_c(t*) - w, x_c(t) = o_c + t d_c, for a finite instant.
//
// Filter for a crossing (a, b), c != a, d_c != 0: with n = b - o_a = hi + lo (two_sum,
// |lo| <= u |hi|, u = 2^-53) and q = fl(hi / d_a), |t* - q| <= (2u + u^2) |q| + 2^-1074; with
// x = fma(q, d_c, o_c), |x - x_c(t*)| <= u |x| + (2u + u^2) |q d_c| + 2^-1074 |d_c| + 2^-1075
// (the 2^-1074 terms cover underflow). slack = fl(4u (|x| + |q| |d_c|)) + fl(2^-1073 (|d_c| + 1))
// exceeds that bound even after its own roundings (a factor (1 - u)^4 against the margin of
// 4u over 2.01u, the 2^-1073 term twice the underflow terms), so fl(x - w) > slack proves
// x_c(t*) > w by monotone rounding, and symmetrically below. An inf or NaN fails both tests.
inline int point_minus(const Line& line, const Instant& instant, int c, double w,
                       exact::PathCounts& counts) {
  const double o = line.origin[c], d = line.direction[c];
  if (d == 0) return sign_of(o - w);  // a rounded difference of doubles keeps its exact sign
  if (instant.axis < 0) {
    const double t = instant.value;
    const double x = std::fma(t, d, o);
    const double slack = std::fabs(x) * 0x1p-52 + 0x1p-1073;
    return exact::detail::side_of(o, d, t, x, slack, w, counts);
  }
  const int a = instant.axis;
  const double b = instant.value;
  if (c == a) return sign_of(b - w);  // the crossing axis is on its boundary b exactly
  const double q = exact::two_sum(b, -line.origin[a]).hi / line.direction[a];
  const double x = std::fma(q, d, o);
  const double slack = (std::fabs(x) + std::fabs(q) * std::fabs(d)) * 0x1p-51 +
                       (std::fabs(d) + 1) * 0x1p-1073;
  const double gap = x - w;
  if (gap > slack) return 1;
  if (gap < -slack) return -1;
  return crossing_point_minus(line, a, b, c, w, counts);
}

}  // namespace detail

/// sign(t_x - t_y) exactly, -1, 0 or +1. Values may be infinite; crossings are finite.
inline int compare(const Line& line, const Instant& x, const Instant& y,
                   exact::PathCounts& counts) {
  if (x.axis < 0 && y.axis < 0) return x.value < y.value ? -1 : x.value > y.value ? 1 : 0;
  if (x.axis < 0 && std::isinf(x.value)) return x.value < 0 ? -1 : 1;
  if (y.axis < 0 && std::isinf(y.value)) return y.value < 0 ? 1 : -1;
  // Rounding is monotone: different correctly rounded doubles decide; equal ones need exactness.
  const auto rounded = [&](const Instant& i) {
    if (i.axis < 0) return i.value;
    const double d = line.direction[i.axis];
    return exact::round_quotient<double>(exact::two_sum(i.value, -line.origin[i.axis]), d, 1.0 / d,
                                         counts);
  };
  const double rx = rounded(x), ry = rounded(y);
  if (rx != ry) return rx < ry ? -1 : 1;
  ++counts.tie_checks;
  ++counts.tie_fallbacks;
  if (x.axis < 0) return -detail::crossing_minus_value(line, y.axis, y.value, x.value);
  if (y.axis < 0) return detail::crossing_minus_value(line, x.axis, x.value, y.value);
  return detail::crossing_minus_crossing(line, x.axis, x.value, y.axis, y.value);
}

/// The instant's time correctly rounded to T (a value instant is returned as it is: it is a T).
/// A crossing's time must be finite in T.
template <class T>
T round_instant(const Line& line, const Instant& instant, exact::PathCounts& counts) {
  if (instant.axis < 0) return static_cast<T>(instant.value);
  const int a = instant.axis;
  const double d = line.direction[a];
  // The same rounding as ExactCrossings::crossing, so the same bits as the flat traversal.
  return exact::round_quotient<T>(exact::two_sum(instant.value, -line.origin[a]), d, 1.0 / d,
                                  counts);
}

/// The voxel index (level 0) on axis c at a finite instant, exactly: at the instant, the
/// contract's floor(x + h); just after or just before it, the limit of that index. The exact
/// point must lie within 2^33 of the lattice's origin (any point of an int32 box does).
inline std::int64_t index_at(const Line& line, const Instant& instant, int c, Side side,
                             exact::PathCounts& counts) {
  ++counts.locations;
  const double d = line.direction[c];
  // floor(x + h) is the largest k with x >= k - h. The limit from the side the point moves
  // away from is the same; from the side it comes from, it is the largest k with x > k - h.
  const bool strict = (side == Side::after && d < 0) || (side == Side::before && d > 0);
  const auto holds = [&](std::int64_t k) {
    const int s = detail::point_minus(line, instant, c, static_cast<double>(k) - line.h, counts);
    return strict ? s > 0 : s >= 0;
  };
  // A guess from the rounded point, then a galloping search that the exact tests steer: the
  // guess is right or one off unless the filter's rounding was wild (cancellation in o + t d).
  constexpr double reach = 0x1p33;
  double estimate = line.origin[c];
  if (d != 0) {
    const double t = instant.axis < 0
                         ? instant.value
                         : exact::two_sum(instant.value, -line.origin[instant.axis]).hi /
                               line.direction[instant.axis];
    estimate = std::fma(t, d, line.origin[c]);
  }
  if (!(std::fabs(estimate) < reach)) estimate = 0;
  std::int64_t low = static_cast<std::int64_t>(std::floor(estimate + line.h));
  std::int64_t high = low + 1;  // invariant once bracketed: holds(low), !holds(high)
  for (std::int64_t stride = 1; !holds(low); stride *= 2) {
    high = low;
    low -= stride;
  }
  for (std::int64_t stride = 1; holds(high); stride *= 2) {
    low = high;
    high += stride;
  }
  while (high - low > 1) {
    const std::int64_t middle = low + (high - low) / 2;
    (holds(middle) ? low : high) = middle;
  }
  return low;
}

/// The voxel at a finite instant on all three axes (see index_at).
inline std::array<std::int64_t, 3> voxel_at(const Line& line, const Instant& instant, Side side,
                                            exact::PathCounts& counts) {
  return {index_at(line, instant, 0, side, counts), index_at(line, instant, 1, side, counts),
          index_at(line, instant, 2, side, counts)};
}

/// The instant at which the run-length list passes from block `from` to block `to` (origins of
/// level `level`, consecutive entries of one list): any axis whose block changed crossed the
/// face between them then, all at the same instant. Moving + that face is the new block's
/// lower one, moving - the old block's.
inline Instant transition(const Line& line, const Index3& from, const Index3& to) {
  for (int a = 0; a < 3; ++a) {
    if (from[a] == to[a]) continue;
    const std::int32_t lower_face_of = to[a] > from[a] ? to[a] : from[a];
    return {a, static_cast<double>(lower_face_of) - line.h};
  }
  return {-1, std::numeric_limits<double>::quiet_NaN()};  // equal blocks: no transition
}

}  // namespace celldda::tree
