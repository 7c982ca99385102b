// Exact ray/sphere decisions, in whatever space the ray and ball share (index or world): whether
// a closed ball meets a ray's segment, the entry time correctly rounded, and the exact order of
// two balls' entry times along one ray.
//
// Method (the style of CGAL's Intersections_3 predicates: every decision a sign of a
// polynomial in the inputs, filtered then exact). For the ray o + t d, t in [t0, t1], and the
// ball |p - c| <= r,
//     f(t) = |o + t d - c|^2 - r^2 = A t^2 - 2 B t + C,   g(t) = d . (o + t d - c) = A t - B,
//     A = d . d,  B = d . (c - o),  C = |c - o|^2 - r^2,  D = B^2 - A C,
// with roots r1 = (B - sqrt D) / A <= v = B / A <= r2 when D >= 0. For every real t,
//     t >= r1   <=>   f(t) <= 0  or  g(t) >= 0,                                         (*)
// so comparing any t with r1 takes two signs, and
//     the ball meets [t0, t1]  <=>  f(t0) <= 0, or g(t0) < 0, D >= 0 and t1 >= r1;
//     t_in = t0 if f(t0) <= 0 (the ray starts in the ball), else r1.
// The rounded entry RN(t_in) is found by (*) at the midpoints beside a double estimate (an
// estimate polished by one Newton step; a bisection over the doubles when it is off), with
// ties to even; the midpoints' signs come from f, g and A evaluated once at the estimate and
// the quadratic's Taylor form (EntryNeighbourhood), a direct evaluation only where that cannot
// tell. Two entries are ordered by their rounded values when those differ (rounding
// is monotone); equal rounded entries are ordered exactly: sign(r1_a - r1_b) =
// sign(B_a - B_b + sqrt D_b - sqrt D_a), decided by squaring twice (degree 8 in the inputs).
//
// Each sign is evaluated first in plain double with a running error bound
// (exact/bounded_double.hpp; skipped for f and g beside an entry, which are near zero by
// construction), then in double-double with one (exact/filtered_value.hpp) and, only when
// that cannot decide, on exact expansions (exact/expansion.hpp); SphereCounts records how
// often each path ran.
//
// Invariant (the input domain, checked by check_sphere_query): every coordinate of o, d and c,
// the radius, t0 and t1 is zero or of magnitude in [2^-60, 2^60]. Then each is a multiple of
// 2^-112 (the ulp at 2^-60), and the quantities tested are polynomials of degree at most 8
// whose terms are multiples of at least 2^-1032 and below 2^500, so no product loses bits and
// nothing overflows (the conditions of the three arithmetics):
//  - f and g at t0, t1 (multiples of 2^-112): f's terms multiples of 2^-448;
//  - f and g at a candidate entry x or a midpoint beside it. A nonzero root has |r1| >= 2^-350
//    (below): candidates are kept to |x| >= 2^-350, whose half-gaps are at least 2^-404, so
//    (x d)^2 is a multiple of 2^(-404-112) squared = 2^-1032;
//  - D (degree 4): multiples of 2^-448; the order's Y^2 and X^2 D (degree 8): 2^-896.
// Magnitudes: |o|, |c|, |t| <= 2^60 and |d| <= 2^60 give |o + t d - c| < 2^122, f < 2^246,
// |B| < 2^123, D < 2^247, Y^2 < 2^500.
// The root floor: B and C are multiples of 2^-224 with |B| < 2^123, A < 2^122. A root t != 0
// has C = t (2B - A t). If C != 0 then |C| >= 2^-224, and |t| < 2^-350 would give
// |C| < 2^-350 (2^124 + 1) < 2^-224. If C == 0 the roots are 0 and 2B/A, |2B/A| > 2^-346.
// A centre that is not a double (a grid's point, points/grid_point_center.hpp) is `center`
// plus a tail of doubles, each a multiple of 2^-112 and at most 2^-52 |center| (both checked):
// the centre is then a multiple of 2^-112 of magnitude below 2^60 (1 + 2^-50), and every bound
// above keeps holding (each has a factor 2 to spare).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/exact/bounded_double.hpp"
#include "celldda/exact/expansion.hpp"
#include "celldda/exact/filtered_value.hpp"
#include "celldda/exact/ieee.hpp"
#include "celldda/points/box_reject.hpp"
#include "celldda/ray.hpp"

namespace celldda::points {

/// The number of doubles beyond `center` that an exact centre may need per axis.
inline constexpr int center_tail_size = 4;

/// The closed ball |p - c| <= radius, in the coordinates of the rays it is tested with. The
/// centre c is `center`, or, on an axis whose tail is not zero, `center` plus the tail exactly
/// (a centre that no double holds: a point of a grid, points/grid_point_center.hpp).
struct Sphere {
  std::array<double, 3> center{};  ///< the centre, or its largest part
  double radius = 0;
  /// The rest of the centre per axis, the zeros ignored: all zero for a double centre.
  /// (grid_point_center.hpp writes the largest first, then zeros; any order means the same.)
  std::array<std::array<double, center_tail_size>, 3> center_tail{};
};

/// True when some axis's centre is not the double `center` alone.
/// Every ball a walk tests asks this, so the twelve doubles' bits are or-ed, which compiles to
/// a few vector instructions, rather than compared one by one: x != 0 (a NaN included) exactly
/// when a bit other than the sign is set.
inline bool has_center_tail(const Sphere& sphere) {
  std::uint64_t bits = 0;
  for (const auto& tail : sphere.center_tail)
    for (double x : tail) bits |= exact::to_bits(x);
  return (bits << 1) != 0;
}

/// Why a ray/sphere query cannot be decided. `none` means it can.
enum class SphereError : std::uint8_t {
  none,
  non_finite,       ///< an origin, direction, t, center or radius component is NaN or infinite
  zero_direction,   ///< the direction is (±0, ±0, ±0)
  reversed_range,   ///< t0 > t1
  negative_radius,  ///< radius < 0
  outside_domain,   ///< a nonzero input of magnitude below 2^-60 or above 2^60
  center_tail,      ///< a centre's tail not a multiple of 2^-112, or above 2^-52 |center|
};

/// The reason in words.
constexpr const char* describe(SphereError error) {
  switch (error) {
    case SphereError::none: return "none";
    case SphereError::non_finite: return "non-finite input";
    case SphereError::zero_direction: return "zero direction";
    case SphereError::reversed_range: return "t0 greater than t1";
    case SphereError::negative_radius: return "negative radius";
    case SphereError::outside_domain: return "input magnitude outside [2^-60, 2^60]";
    case SphereError::center_tail: return "a centre needs bits below 2^-112";
  }
  return "unknown";
}

/// The domain's bounds on every nonzero input magnitude (see the invariant above).
inline constexpr double domain_min = 0x1p-60;
inline constexpr double domain_max = 0x1p60;

/// How the decisions were reached: the evidence that the filter serves almost every case and
/// that the exact fallback runs.
struct SphereCounts {
  std::uint64_t sign_tests = 0;         ///< signs of f, g, D or the order's terms
  std::uint64_t sign_plain = 0;         ///< ... of which plain double decided
  std::uint64_t sign_fallbacks = 0;     ///< ... of which the filters left to exact expansions
  std::uint64_t roundings = 0;          ///< entry times r1 rounded
  std::uint64_t rounding_searches = 0;  ///< ... of which the estimate's neighbourhood missed (bisection)
  std::uint64_t entry_sides = 0;        ///< midpoints beside an entry placed (side_near)
  std::uint64_t entry_side_fallbacks = 0;  ///< ... of which the Taylor form's bounds could not tell
  std::uint64_t orders = 0;             ///< entry times compared
  std::uint64_t order_algebraic = 0;    ///< ... of which equal rounded times needed the exact order
  std::uint64_t box_rejections = 0;     ///< balls whose bounding box the segment surely misses
  std::uint64_t box_settled_ends = 0;   ///< ends t0, t1 surely outside the box: their signs skipped

  SphereCounts& operator+=(const SphereCounts& o) {
    sign_tests += o.sign_tests;
    sign_plain += o.sign_plain;
    sign_fallbacks += o.sign_fallbacks;
    roundings += o.roundings;
    rounding_searches += o.rounding_searches;
    entry_sides += o.entry_sides;
    entry_side_fallbacks += o.entry_side_fallbacks;
    orders += o.orders;
    order_algebraic += o.order_algebraic;
    box_rejections += o.box_rejections;
    box_settled_ends += o.box_settled_ends;
    return *this;
  }
};

/// What one ray meets of one ball.
struct SphereEntry {
  SphereError error = SphereError::none;
  bool hit = false;           ///< the closed ball meets the points at t in [t0, t1]
  bool inside_at_t0 = false;  ///< hit at t0: the point at t0 lies in the ball (t_in = t0)
  double t = 0;               ///< when hit: RN(t_in), t_in the smallest t in [t0, t1] in the ball
};

namespace detail {

// On the bits, as every ball a walk tests asks it four times: a double's bits without the sign
// are ordered as its magnitude (infinities and NaNs above every finite value), and 2^k's are
// (1023 + k) << 52, so one unsigned comparison tests |x| in [2^-60, 2^60].
inline bool in_domain(double x) {
  constexpr std::uint64_t lowest = std::uint64_t{1023 - 60} << 52;   // domain_min's bits
  constexpr std::uint64_t highest = std::uint64_t{1023 + 60} << 52;  // domain_max's
  static_assert(domain_min == 0x1p-60 && domain_max == 0x1p60, "the bits above are these");
  const std::uint64_t magnitude = exact::to_bits(x) << 1 >> 1;
  return (magnitude == 0) | (magnitude - lowest <= highest - lowest);
}

// center_tail when a tail component is not a multiple of 2^-112 or above 2^-52 |center|;
// `has_tail` is has_center_tail(sphere).
inline SphereError center_tail_error(const Sphere& sphere, bool has_tail) {
  if (!has_tail) return SphereError::none;
  for (int axis = 0; axis < 3; ++axis)
    for (double x : sphere.center_tail[axis]) {
      // |x| <= 2^-52 |center| <= 2^8 keeps x * 2^112 finite and exact (a power of two).
      if (!std::isfinite(x) || !(std::fabs(x) <= 0x1p-52 * std::fabs(sphere.center[axis])))
        return SphereError::center_tail;
      const double scaled = x * 0x1p112;
      if (std::trunc(scaled) != scaled) return SphereError::center_tail;
    }
  return SphereError::none;
}

// check_sphere_query's answer for this ball and a ray it accepts (with any ball): the ball's
// own reasons, in the same order. A walk checks its ray once and then each ball with this.
// `has_tail` is has_center_tail(sphere), which the caller asks once for all its uses.
inline SphereError check_ball(const Sphere& sphere, bool has_tail) {
  // The common case first, without a branch per value: in_domain is false for an infinity and
  // a NaN, so four values in the domain and a radius not below 0 leave only the tail to check.
  const bool accepted = in_domain(sphere.center[0]) & in_domain(sphere.center[1]) &
                        in_domain(sphere.center[2]) & in_domain(sphere.radius) &
                        (sphere.radius >= 0);
  if (accepted) return center_tail_error(sphere, has_tail);
  for (double x : sphere.center)
    if (!std::isfinite(x)) return SphereError::non_finite;
  if (!std::isfinite(sphere.radius)) return SphereError::non_finite;
  if (sphere.radius < 0) return SphereError::negative_radius;
  for (double x : sphere.center)
    if (!in_domain(x)) return SphereError::outside_domain;
  if (!in_domain(sphere.radius)) return SphereError::outside_domain;
  return center_tail_error(sphere, has_tail);
}

}  // namespace detail

/// The first reason the query is outside the domain above, or none.
inline SphereError check_sphere_query(const Ray<double>& ray, const Sphere& sphere) {
  const std::array<double, 9> coordinates{ray.origin[0],    ray.origin[1],    ray.origin[2],
                                          ray.direction[0], ray.direction[1], ray.direction[2],
                                          sphere.center[0], sphere.center[1], sphere.center[2]};
  for (double x : coordinates)
    if (!std::isfinite(x)) return SphereError::non_finite;
  if (!std::isfinite(ray.t0) || !std::isfinite(ray.t1) || !std::isfinite(sphere.radius))
    return SphereError::non_finite;
  if (ray.direction[0] == 0 && ray.direction[1] == 0 && ray.direction[2] == 0)
    return SphereError::zero_direction;
  if (ray.t0 > ray.t1) return SphereError::reversed_range;
  if (sphere.radius < 0) return SphereError::negative_radius;
  for (double x : coordinates)
    if (!detail::in_domain(x)) return SphereError::outside_domain;
  if (!detail::in_domain(ray.t0) || !detail::in_domain(ray.t1) || !detail::in_domain(sphere.radius))
    return SphereError::outside_domain;
  return detail::center_tail_error(sphere, has_center_tail(sphere));
}

/// A radius whose ball about the double `center` holds the sphere's ball: the radius plus every
/// tail component's magnitude, rounded up. Each of the (at most 12) additions rounds down by
/// at most a factor (1 - 2^-53), and the last product by (1 - 2^-53) too; (1 - 2^-53)^13
/// (1 + 2^-48) > 1, so the result is at least the exact sum.
inline double enclosing_radius(const Sphere& sphere) {
  if (!has_center_tail(sphere)) return sphere.radius;
  double sum = sphere.radius;
  for (const auto& tail : sphere.center_tail)
    for (double x : tail) sum += std::fabs(x);
  return sum * (1 + 0x1p-48);
}

namespace detail {

/// One ray and one ball: the inputs of every polynomial below.
struct Query {
  Query(const Ray<double>& r, const Sphere& s) : Query(r, s, has_center_tail(s)) {}
  /// With has_center_tail(s) already known.
  Query(const Ray<double>& r, const Sphere& s, bool tail) : ray(r), sphere(s), has_tail(tail) {}

  const Ray<double>& ray;
  const Sphere& sphere;
  bool has_tail;  ///< has_center_tail(sphere), asked once rather than by every polynomial
};

// The polynomials, on the number type N (BoundedDouble, FilteredValue or Expansion), in the
// inputs' own doubles; t is x + h (h = 0 for a double, half a gap for a midpoint).

template <class N>
N center_of(const Query& q, int axis) {  // c on one axis, exactly
  N c(q.sphere.center[axis]);
  if (!q.has_tail) return c;
  for (double x : q.sphere.center_tail[axis])
    if (x != 0) c = c + N(x);
  return c;
}

template <class N>
N point_offset(const Query& q, int axis, const N& t) {  // o + t d - c on one axis
  return N(q.ray.origin[axis]) - center_of<N>(q, axis) + t * N(q.ray.direction[axis]);
}

template <class N>
N excess(const Query& q, const N& t) {  // f(t)
  N sum = -(N(q.sphere.radius) * N(q.sphere.radius));
  for (int axis = 0; axis < 3; ++axis) {
    const N p = point_offset(q, axis, t);
    sum = sum + p * p;
  }
  return sum;
}

template <class N>
N slope(const Query& q, const N& t) {  // g(t) = f'(t) / 2
  N sum{};
  for (int axis = 0; axis < 3; ++axis)
    sum = sum + N(q.ray.direction[axis]) * point_offset(q, axis, t);
  return sum;
}

template <class N>
N half_linear(const Query& q) {  // B
  N sum{};
  for (int axis = 0; axis < 3; ++axis)
    sum = sum + N(q.ray.direction[axis]) * (center_of<N>(q, axis) - N(q.ray.origin[axis]));
  return sum;
}

template <class N>
N discriminant(const Query& q) {  // D = B^2 - A C, each axis's c - o formed once for B and C
  N a{}, b{}, c = -(N(q.sphere.radius) * N(q.sphere.radius));
  for (int axis = 0; axis < 3; ++axis) {
    const N d(q.ray.direction[axis]);
    const N e = center_of<N>(q, axis) - N(q.ray.origin[axis]);
    a = a + d * d;
    b = b + d * e;
    c = c + e * e;
  }
  return b * b - a * c;
}

template <class Expression>
CELLDDA_COLD int exact_fallback_sign(const Expression& expression, SphereCounts* counts) {
  if (counts) ++counts->sign_fallbacks;
  return expression(exact::Expansion{}).sign();
}

/// Where a sign's evaluation starts: in plain double, or, for a value near zero by construction
/// (f and g beside an entry), where plain double would not decide, in double-double.
enum class FirstFilter : std::uint8_t { plain_double, double_double };

/// The exact sign of expression(N{}) (a generic lambda building one polynomial in N): the
/// filters first (plain double unless `first` says otherwise, then double-double), exact
/// expansions when they cannot decide.
template <class Expression>
int exact_sign(const Expression& expression, SphereCounts* counts,
               FirstFilter first = FirstFilter::plain_double) {
  if (counts) ++counts->sign_tests;
  if (first == FirstFilter::plain_double) {
    const int quick = expression(exact::BoundedDouble{}).sign();
    if (quick != exact::BoundedDouble::undecided) {
      if (counts) ++counts->sign_plain;
      return quick;
    }
  }
  const int filtered = expression(exact::FilteredValue{}).sign();
  if (filtered != exact::FilteredValue::undecided) return filtered;
  return exact_fallback_sign(expression, counts);
}

inline int excess_sign(const Query& q, double x, double h, SphereCounts* counts,
                       FirstFilter first = FirstFilter::plain_double) {
  return exact_sign([&](auto zero) { using N = decltype(zero); return excess(q, N(x, h)); },
                    counts, first);
}

inline int slope_sign(const Query& q, double x, double h, SphereCounts* counts,
                      FirstFilter first = FirstFilter::plain_double) {
  return exact_sign([&](auto zero) { using N = decltype(zero); return slope(q, N(x, h)); },
                    counts, first);
}

/// sign(x - r1) by (*) from f = sign f(x) >= 0 and g = sign g(x), given D >= 0 (where f < 0
/// the side is +1 without g). f > 0 with g == 0 would put the vertex outside the ball, which
/// D >= 0 excludes.
inline int side_of_signs(int f, int g) {
  if (f > 0) return g > 0 ? 1 : -1;
  return g > 0 ? 1 : 0;
}

/// sign(x + h - r1) by (*), given D >= 0.
inline int side_of_entry(const Query& q, double x, double h, SphereCounts* counts) {
  const int f = excess_sign(q, x, h, counts, FirstFilter::double_double);
  if (f < 0) return 1;
  return side_of_signs(f, slope_sign(q, x, h, counts, FirstFilter::double_double));
}

/// side_of_entry where side_near's bounds could not decide: counted, out of line.
CELLDDA_COLD inline int side_fallback(const Query& q, double x, double h, SphereCounts* counts) {
  if (counts) ++counts->entry_side_fallbacks;
  return side_of_entry(q, x, h, counts);
}

/// The smallest nonzero |r1| (the root floor above).
inline constexpr double root_floor = 0x1p-350;

/// f, g and A = d . d at a double x0, from which the signs side_of_entry takes at any point
/// x0 + delta near x0 follow in a few operations instead of a new evaluation of each
/// polynomial, by the Taylor form of the quadratic (exact in real arithmetic):
///     f(x0 + delta) = f(x0) + 2 delta g(x0) + delta^2 A,   g(x0 + delta) = g(x0) + delta A.
/// f(x0) is the small difference of large terms (x0 is near r1), so it is evaluated in
/// double-double and only then rounded to one double with its bound (BoundedDouble, as g and
/// A): its relative error is then about u, while plain double would err by u times the terms.
/// The Taylor form itself is evaluated in plain double: at a midpoint beside r1, f(x0) and
/// 2 delta g(x0) cancel to about |g| |x0 + delta - r1|, which its bound exceeds only when the
/// midpoint lies within a few roundings of r1 (side_near's fallback then evaluates directly).
/// delta = (x - x0) + h (x - x0 by two_sum, h a half gap). The quanta stay within the
/// header's: x0 and x are doubles of magnitude at least root_floor, so delta's parts are
/// multiples of 2^-404; f(x0)'s terms are multiples of 2^-1028 and g(x0)'s of 2^-626, A's of
/// 2^-224, and so are their roundings, so delta^2 A and delta g(x0) are multiples of 2^-1032,
/// and every product's operands have quanta whose product is at least that.
struct EntryNeighbourhood {
  double x0 = 0;
  exact::BoundedDouble f, g, a;
};

/// f and g are excess() and slope() at x0, term for term, each axis's o + x0 d - c formed once
/// for both.
inline EntryNeighbourhood neighbourhood_of(const Query& q, double x0) {
  using F = exact::FilteredValue;
  F f = -(F(q.sphere.radius) * F(q.sphere.radius)), g{}, a{};
  for (int axis = 0; axis < 3; ++axis) {
    const F d(q.ray.direction[axis]);
    const F p = point_offset(q, axis, F(x0));
    f = f + p * p;
    g = g + d * p;
    a = a + d * d;
  }
  return {x0, f.bounded(), g.bounded(), a.bounded()};
}

/// side_of_entry(q, x, h) from the neighbourhood's Taylor form where its bounds prove the
/// signs; where they cannot, side_of_entry itself (its filter, then exact expansions).
inline int side_near(const Query& q, const EntryNeighbourhood& around, double x, double h,
                     SphereCounts* counts) {
  using B = exact::BoundedDouble;
  if (counts) ++counts->entry_sides;
  const exact::TwoTerm offset = exact::two_sum(x, -around.x0);
  const B delta = B(offset.hi, offset.lo) + B(h);
  const int f = (around.f + B(2) * delta * around.g + delta * delta * around.a).sign();
  if (f == B::undecided) return side_fallback(q, x, h, counts);
  if (f < 0) return 1;
  const int g = (around.g + delta * around.a).sign();
  if (g == B::undecided) return side_fallback(q, x, h, counts);
  return side_of_signs(f, g);
}

/// A double near r1 in [lo, hi]: the stable root formula in double, then one Newton step on
/// f and g evaluated in double-double at that estimate, whose neighbourhood (above) is left in
/// `around`. Only an estimate: side_near checks it.
inline double estimate_entry(const Query& q, double lo, double hi, EntryNeighbourhood& around) {
  double a = 0, b = 0, c = -q.sphere.radius * q.sphere.radius;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = q.ray.direction[axis];
    const double e = q.sphere.center[axis] - q.ray.origin[axis];
    a += d * d;
    b += d * e;
    c += e * e;
  }
  const double s = std::sqrt(std::max(0.0, b * b - a * c));
  double x = b > 0 ? c / (b + s) : (b - s) / a;  // (b - s)/a without cancellation
  // x is finite: b + s > 0 when b > 0, and a >= 2^-120 (the domain).
  x = std::min(std::max(x, lo), hi);
  around = neighbourhood_of(q, x);
  const double f = around.f.estimate();
  const double g = around.g.estimate();
  if (g != 0) {
    const double polished = x - f / (2 * g);
    if (polished >= lo && polished <= hi) x = polished;
  }
  return x;
}

/// The doubles as int64 keys in the same order (±0 both 0).
inline std::int64_t ordered_key(double x) {
  const auto magnitude = static_cast<std::int64_t>(exact::to_bits(std::fabs(x)));
  return x < 0 ? -magnitude : magnitude;
}

inline double from_ordered_key(std::int64_t key) {
  const double magnitude = exact::from_bits<double>(static_cast<std::uint64_t>(key < 0 ? -key : key));
  return key < 0 ? -magnitude : magnitude;
}

/// RN(r1), given y < r1 < next_up(y) and |y| >= root_floor: the midpoint decides, ties to
/// even.
inline double round_between(const Query& q, double y, SphereCounts* counts) {
  const double up = exact::next_up(y);
  const int side = side_of_entry(q, y, (up - y) / 2, counts);
  if (side > 0) return y;
  if (side < 0) return up;
  return exact::has_even_significand(y) ? y : up;
}

/// The bisection fallback: the smallest double y in [lo, hi] with y >= r1, then the
/// midpoint below it. side(hi) >= 0 and r1 >= lo.
CELLDDA_COLD inline double bisect_entry(const Query& q, double lo, double hi, SphereCounts* counts) {
  if (counts) ++counts->rounding_searches;
  if (side_of_entry(q, lo, 0, counts) >= 0) return lo;  // r1 == lo
  std::int64_t below = ordered_key(lo), above = ordered_key(hi);  // side < 0, side >= 0
  while (above - below > 1) {
    const std::int64_t middle = below + (above - below) / 2;
    if (side_of_entry(q, from_ordered_key(middle), 0, counts) >= 0)
      above = middle;
    else
      below = middle;
  }
  const double y = from_ordered_key(above);
  if (side_of_entry(q, y, 0, counts) == 0) return y;
  return round_between(q, from_ordered_key(below), counts);
}

/// RN(r1) by a search from a start x in [lo, hi], given r1 in [lo, hi] and [lo, hi] on one
/// side of 0 with |lo|, |hi| >= root_floor: two moves of one double at most, then bisection.
/// A move never leaves [lo, hi]: r1 lies in it, so its midpoints beyond lo and hi are on the
/// known side. Every start gives the same answer; a good one (the estimate) saves the
/// bisection. The moves' signs come from `around`, a neighbourhood of a double in [lo, hi].
inline double round_entry_from(const Query& q, double lo, double hi, double x,
                               const EntryNeighbourhood& around, SphereCounts* counts) {
  for (int move = 0; move < 3; ++move) {
    const double down = exact::next_down(x), up = exact::next_up(x);
    const int below = side_near(q, around, x, (down - x) / 2, counts);  // sign(mid_below - r1)
    if (below > 0) {
      x = down;
      continue;
    }
    const int above = side_near(q, around, x, (up - x) / 2, counts);
    if (above < 0) {
      x = up;
      continue;
    }
    const bool even = exact::has_even_significand(x);
    if (below == 0 && !even) return down;
    if (above == 0 && !even) return up;
    return x;
  }
  return bisect_entry(q, lo, hi, counts);
}

/// round_entry_from with the neighbourhood of the start itself.
inline double round_entry_from(const Query& q, double lo, double hi, double x,
                               SphereCounts* counts) {
  return round_entry_from(q, lo, hi, x, neighbourhood_of(q, x), counts);
}

/// RN(r1), given D >= 0 and t0 < r1 <= t1.
inline double round_entry(const Query& q, SphereCounts* counts) {
  if (counts) ++counts->roundings;
  const double t0 = q.ray.t0, t1 = q.ray.t1;
  // The candidates' side of 0, so that every candidate and midpoint has |x| >= root_floor.
  bool positive = t0 >= 0;
  if (!positive && t1 >= 0) {
    const int zero = side_of_entry(q, 0, 0, counts);
    if (zero == 0) return 0.0;
    positive = zero < 0;
  }
  const double lo = positive ? std::max(t0, root_floor) : t0;
  const double hi = positive ? t1 : std::min(t1, -root_floor);
  EntryNeighbourhood around;
  const double estimate = estimate_entry(q, lo, hi, around);
  return round_entry_from(q, lo, hi, estimate, around, counts);
}

/// sign(r1_a - r1_b) exactly, given D_a, D_b >= 0 (one ray, two balls). With X = B_a - B_b,
/// r1_a - r1_b = (X + sqrt D_b - sqrt D_a) / A.
CELLDDA_COLD inline int compare_roots(const Query& qa, const Query& qb, SphereCounts* counts) {
  const auto x_term = [&](auto zero) {
    using N = decltype(zero);
    return half_linear<N>(qa) - half_linear<N>(qb);
  };
  const int sx = exact_sign(x_term, counts);
  const int sdb = exact_sign([&](auto zero) { return discriminant<decltype(zero)>(qb); }, counts);
  // sigma = sign(X + sqrt D_b)
  int sigma;
  if (sx >= 0) {
    sigma = (sx > 0 || sdb > 0) ? 1 : 0;
  } else {
    sigma = exact_sign([&](auto zero) {
      const auto x = x_term(zero);
      return discriminant<decltype(zero)>(qb) - x * x;
    }, counts);
  }
  if (sigma < 0) return -1;  // X + sqrt D_b < 0 <= sqrt D_a
  if (sigma == 0)
    return exact_sign([&](auto zero) { return discriminant<decltype(zero)>(qa); }, counts) > 0
               ? -1 : 0;
  // X + sqrt D_b > 0: the sign of (X + sqrt D_b)^2 - D_a = Y + 2 X sqrt D_b.
  const auto y_term = [&](auto zero) {
    using N = decltype(zero);
    const N x = x_term(zero);
    return x * x + discriminant<N>(qb) - discriminant<N>(qa);
  };
  const int sy = exact_sign(y_term, counts);
  if (sx == 0 || sdb == 0) return sy;
  if (sy == 0 || sy == sx) return sx;
  // Opposite signs: |Y| against 2 |X| sqrt D_b, squared.
  return sy * exact_sign([&](auto zero) {
    using N = decltype(zero);
    const N y = y_term(zero);
    const N x = x_term(zero);
    return y * y - (x + x) * (x + x) * discriminant<N>(qb);
  }, counts);
}

// sphere_entry for a ray that check_sphere_query accepts (with any ball): only the ball is
// checked, so that a walk checks its ray once, not at every ball.
inline SphereEntry sphere_entry_of_valid_ray(const Ray<double>& ray, const Sphere& sphere,
                                             SphereCounts* counts) {
  SphereEntry entry;
  const bool has_tail = has_center_tail(sphere);  // asked once: a scan of twelve doubles
  entry.error = check_ball(sphere, has_tail);
  if (entry.error != SphereError::none) return entry;
  const double reach = has_tail ? enclosing_radius(sphere) : sphere.radius;
  const BoxTimes box = box_times(ray, sphere.center, reach);
  if (box_surely_missed(ray, box)) {  // most balls a walk tests
    if (counts) ++counts->box_rejections;
    return entry;
  }
  // An end outside the box settles its signs (most balls the box does not refuse: a walk's
  // segment starts and ends far from them). The ball's points on the line lie in its box, in
  // [T_in, T_out], so r1 >= T_in when D >= 0. t0 < enter <= T_in puts o + t0 d outside the
  // box, so f(t0) > 0, and, when D >= 0, t0 < r1, so g(t0) < 0 by (*): of the three signs
  // that decide at t0 only D's is left. leave < t1 gives r1 <= T_out < t1 when D >= 0: the
  // signs at t1 would say t1 >= r1, and are not needed.
  const bool starts_outside = ray.t0 < box.enter;
  const bool ends_outside = box.leave < ray.t1;
  if (counts) counts->box_settled_ends += static_cast<unsigned>(starts_outside) + ends_outside;
  const detail::Query q{ray, sphere, has_tail};
  if (!starts_outside) {
    if (detail::excess_sign(q, ray.t0, 0, counts) <= 0) {
      entry.hit = entry.inside_at_t0 = true;
      entry.t = ray.t0;
      return entry;
    }
    // f(t0) > 0 and g(t0) >= 0: t0 lies beyond the ball (or there is none).
    if (detail::slope_sign(q, ray.t0, 0, counts) >= 0) return entry;
  }
  const int disc = detail::exact_sign(
      [&](auto zero) { return detail::discriminant<decltype(zero)>(q); }, counts);
  if (disc < 0) return entry;
  // Now t0 < r1: hit iff t1 >= r1, by (*).
  if (!ends_outside && detail::excess_sign(q, ray.t1, 0, counts) > 0 &&
      detail::slope_sign(q, ray.t1, 0, counts) < 0)
    return entry;
  entry.hit = true;
  entry.t = detail::round_entry(q, counts);
  return entry;
}

}  // namespace detail

/// Whether the closed ball meets the ray's points for t in [t0, t1] (tangent rays meet it),
/// and if so where it enters: t0 when the ray starts inside, else RN(r1) (correctly rounded,
/// ties to even). The decisions are exact; `counts` (optional) records their paths. A ball
/// whose bounding box the segment surely misses (box_reject.hpp) is refused first, in double,
/// and an end of the segment surely outside the box needs no sign of its own.
inline SphereEntry sphere_entry(const Ray<double>& ray, const Sphere& sphere,
                                SphereCounts* counts = nullptr) {
  SphereEntry entry;
  entry.error = check_sphere_query(ray, sphere);
  if (entry.error != SphereError::none) return entry;
  return detail::sphere_entry_of_valid_ray(ray, sphere, counts);
}

/// The exact sign of t_in(a) - t_in(b) for two balls that the same ray hits (`ea`, `eb` are
/// their sphere_entry results): -1 when a is entered first, 0 when both at the same time.
/// Rounded times that differ decide (rounding is monotone); equal ones are compared exactly.
inline int compare_entries(const Ray<double>& ray, const Sphere& a, const SphereEntry& ea,
                           const Sphere& b, const SphereEntry& eb, SphereCounts* counts = nullptr) {
  if (counts) ++counts->orders;
  if (ea.t != eb.t) return ea.t < eb.t ? -1 : 1;
  if (ea.inside_at_t0 || eb.inside_at_t0)  // t_in = t0 < r1 of the other
    return static_cast<int>(eb.inside_at_t0) - static_cast<int>(ea.inside_at_t0);
  if (counts) ++counts->order_algebraic;
  return detail::compare_roots(detail::Query{ray, a}, detail::Query{ray, b}, counts);
}

}  // namespace celldda::points
