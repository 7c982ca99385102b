// Exact instants along a ray, and where the exact point is at one: what a descent into a block
// entry and an exact clip need. An instant is either a parameter value t or the instant
// t* = (b - o_a) / d_a at which axis a meets the plane x_a = b, taken exactly (never its
// rounded time). Everything here decides exactly; floating-point filters with derived error
// bounds answer first, the exact accumulator when they cannot.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/index_search.hpp"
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

// The filter's estimate of a finite instant's time, computed once for the three axes: the
// value itself, or q = fl(fl(b - o_a) / d_a) for a crossing (a, b).
inline double estimated_time(const Line& line, const Instant& instant) {
  if (instant.axis < 0) return instant.value;
  const int a = instant.axis;
  return exact::two_sum(instant.value, -line.origin[a]).hi / line.direction[a];
}

// The filter's estimate x of x_c(t*), x_c(t) = o_c + t d_c, for a finite instant whose
// estimated_time() is `time`, and the slack beyond which fl(x - w) has the exact sign of
// x_c(t*) - w for any double w: 0 where x is x_c(t*) itself.
//
// For a crossing (a, b) and c != a, d_c != 0: with n = b - o_a = hi + lo (two_sum, |lo| <= u
// |hi|, u = 2^-53) and q = fl(hi / d_a), |t* - q| <= (2u + u^2) |q| + 2^-1074; with x = fma(q,
// d_c, o_c), |x - x_c(t*)| <= u |x| + (2u + u^2) |q d_c| + 2^-1074 |d_c| + 2^-1075 (the 2^-1074
// terms cover underflow). slack = fl(4u (|x| + |q| |d_c|)) + fl(2^-1073 (|d_c| + 1)) exceeds
// that bound even after its own roundings (a factor (1 - u)^4 against the margin of 4u over
// 2.01u, the 2^-1073 term twice the underflow terms), so fl(x - w) > slack proves x_c(t*) > w
// by monotone rounding, and symmetrically below. For a value t: locate()'s slack (location.hpp).
// An inf or NaN fails both tests.
struct PointEstimate {
  double x;
  double slack;
};

inline PointEstimate point_estimate(const Line& line, const Instant& instant, double time, int c) {
  const double o = line.origin[c], d = line.direction[c];
  if (d == 0) return {o, 0};
  if (instant.axis < 0) {
    const double x = std::fma(time, d, o);
    return {x, std::fabs(x) * 0x1p-52 + 0x1p-1073};
  }
  if (c == instant.axis) return {instant.value, 0};  // the crossing axis is on its boundary b
  const double q = time;
  const double x = std::fma(q, d, o);
  return {x, (std::fabs(x) + std::fabs(q) * std::fabs(d)) * 0x1p-51 + (std::fabs(d) + 1) * 0x1p-1073};
}

// The exact sign of x_c(t*) - w for a finite instant whose estimated_time() is `time`: the
// filter of point_estimate(), then the exact sign.
inline int point_minus(const Line& line, const Instant& instant, double time, int c, double w,
                       exact::PathCounts& counts) {
  const PointEstimate estimate = point_estimate(line, instant, time, c);
  const double gap = estimate.x - w;
  if (gap > estimate.slack) return 1;
  if (gap < -estimate.slack) return -1;
  if (estimate.slack == 0) return 0;  // x is the point itself, and a difference of doubles
                                      // rounds to 0 only when they are equal
  const double o = line.origin[c], d = line.direction[c];
  if (instant.axis < 0) return exact::detail::side_of(o, d, time, estimate.x, estimate.slack, w, counts);
  return crossing_point_minus(line, instant.axis, instant.value, c, w, counts);
}

}  // namespace detail

/// The instant's time correctly rounded to double, the filter of compare(): a value instant's
/// value itself (infinite too), a crossing's quotient RN((b - o_a) / d_a).
inline double rounded_time(const Line& line, const Instant& instant, exact::PathCounts& counts) {
  if (instant.axis < 0) return instant.value;
  const double d = line.direction[instant.axis];
  return exact::round_quotient<double>(exact::two_sum(instant.value, -line.origin[instant.axis]), d,
                                       1.0 / d, counts);
}

/// sign(t_x - t_y) exactly, -1, 0 or +1, given each instant's rounded_time() (a caller that
/// compares one instant with several rounds it once). Values may be infinite; crossings are
/// finite.
inline int compare(const Line& line, const Instant& x, double x_time, const Instant& y,
                   double y_time, exact::PathCounts& counts) {
  // Rounding is monotone: different correctly rounded doubles decide; equal ones need exactness.
  if (x_time != y_time) return x_time < y_time ? -1 : 1;
  if (x.axis < 0 && y.axis < 0) return 0;
  // An infinite value beyond a crossing whose time rounds to the same infinity.
  if (x.axis < 0 && std::isinf(x.value)) return x.value < 0 ? -1 : 1;
  if (y.axis < 0 && std::isinf(y.value)) return y.value < 0 ? 1 : -1;
  ++counts.tie_checks;
  ++counts.tie_fallbacks;
  if (x.axis < 0) return -detail::crossing_minus_value(line, y.axis, y.value, x.value);
  if (y.axis < 0) return detail::crossing_minus_value(line, x.axis, x.value, y.value);
  return detail::crossing_minus_crossing(line, x.axis, x.value, y.axis, y.value);
}

/// sign(t_x - t_y) exactly, -1, 0 or +1. Values may be infinite; crossings are finite.
inline int compare(const Line& line, const Instant& x, const Instant& y,
                   exact::PathCounts& counts) {
  return compare(line, x, rounded_time(line, x, counts), y, rounded_time(line, y, counts), counts);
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

/// The voxel (level 0) at a finite instant, exactly, with what the limits just after and just
/// before the instant need: the axes on which the exact point lies on its voxel's lower face.
/// Only on those can a limit differ from the voxel at the instant, by one index: on an axis
/// moving - the point is below the face just after the instant, on one moving + just before.
struct InstantVoxel {
  std::array<std::int64_t, 3> at{};  ///< the contract's floor(x + h) on each axis
  unsigned on_face = 0;              ///< bit c: x_c = at[c] - h exactly

  /// The voxel at the instant (Side::at) or its limit on one side; `line` (Line or
  /// world::WorldLine) gives each axis's index direction.
  template <class LineT>
  std::array<std::int64_t, 3> on(Side side, const LineT& line) const {
    std::array<std::int64_t, 3> voxel = at;
    if (side == Side::at) return voxel;
    const int below_the_face_moving = side == Side::after ? -1 : 1;
    for (int c = 0; c < 3; ++c)
      if ((on_face >> c & 1u) && line.index_direction(c) == below_the_face_moving) --voxel[c];
    return voxel;
  }
};

namespace detail {

// locate_voxel's filter on the three axes at once, the common case of every descent and clip:
// on each axis point_estimate()'s x and slack prove the voxel floor(x + h) when x is farther
// than the slack from both its faces (the point then lies strictly inside), and an exact x
// (slack 0) proves it when it lies between them (on the lower one: on_face). False, with
// nothing written, when an axis is not proven so or |x| >= 2^40; locate_voxel then decides
// axis by axis. The portable form, and the reference the vector form is tested against.
inline bool locate_voxel_quickly_portable(const Line& line, const Instant& instant, double time,
                                          InstantVoxel& voxel) {
  std::array<double, 3> at{};
  unsigned on_face = 0;
  bool proven = true;
  for (int c = 0; c < 3; ++c) {
    const PointEstimate estimate = point_estimate(line, instant, time, c);
    const double x = estimate.x, slack = estimate.slack;
    at[c] = std::floor(x + line.h);
    const double lower = at[c] - line.h, upper = lower + 1;  // exact: at[c] is an integer
    const bool clear = (x - lower > slack) & (upper - x > slack);
    const bool exact = slack == 0;
    proven = proven & (std::fabs(x) < 0x1p40) & (clear | (exact & (x >= lower) & (x < upper)));
    on_face |= static_cast<unsigned>(exact & (x == lower)) << c;
  }
  if (!proven) return false;
  for (int c = 0; c < 3; ++c) voxel.at[c] = static_cast<std::int64_t>(at[c]);
  voxel.on_face = on_face;
  return true;
}

#if defined(__AVX2__) && defined(__FMA__)
// The same tests in one vector, the fourth lane repeating axis z (as locate_ends_quickly_avx2
// in location.hpp, for the same reasons). x and slack are point_estimate()'s, operation for
// operation: the instant's kind picks the slack's formula for all lanes, then the crossing's
// own axis (its boundary) and the axes that do not move (their origin, which fma(t, 0, o) is
// not when the estimated time overflowed) take their exact x and the slack 0.
inline bool locate_voxel_quickly_avx2(const Line& line, const Instant& instant, double time,
                                      InstantVoxel& voxel) {
  const __m256d origin = _mm256_setr_pd(line.origin[0], line.origin[1], line.origin[2], line.origin[2]);
  const __m256d direction =
      _mm256_setr_pd(line.direction[0], line.direction[1], line.direction[2], line.direction[2]);
  const __m256d magnitude_bits = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
  const __m256d zero = _mm256_setzero_pd();
  const __m256d t = _mm256_set1_pd(time);
  __m256d x = _mm256_fmadd_pd(t, direction, origin);
  const __m256d x_magnitude = _mm256_and_pd(x, magnitude_bits);
  __m256d slack;
  if (instant.axis < 0) {
    slack = _mm256_add_pd(_mm256_mul_pd(x_magnitude, _mm256_set1_pd(0x1p-52)), _mm256_set1_pd(0x1p-1073));
  } else {
    const __m256d d_magnitude = _mm256_and_pd(direction, magnitude_bits);
    const __m256d moved = _mm256_mul_pd(_mm256_and_pd(t, magnitude_bits), d_magnitude);
    slack = _mm256_add_pd(_mm256_mul_pd(_mm256_add_pd(x_magnitude, moved), _mm256_set1_pd(0x1p-51)),
                          _mm256_mul_pd(_mm256_add_pd(d_magnitude, _mm256_set1_pd(1)), _mm256_set1_pd(0x1p-1073)));
    const __m256d own_axis = _mm256_castsi256_pd(
        _mm256_cmpeq_epi64(_mm256_setr_epi64x(0, 1, 2, 2), _mm256_set1_epi64x(instant.axis)));
    x = _mm256_blendv_pd(x, _mm256_set1_pd(instant.value), own_axis);
    slack = _mm256_blendv_pd(slack, zero, own_axis);
  }
  const __m256d still = _mm256_cmp_pd(direction, zero, _CMP_EQ_OQ);
  x = _mm256_blendv_pd(x, origin, still);
  slack = _mm256_blendv_pd(slack, zero, still);
  const __m256d h = _mm256_set1_pd(line.h);
  const __m256d at = _mm256_floor_pd(_mm256_add_pd(x, h));
  const __m256d lower = _mm256_sub_pd(at, h);
  const __m256d upper = _mm256_add_pd(lower, _mm256_set1_pd(1));
  const __m256d clear = _mm256_and_pd(_mm256_cmp_pd(_mm256_sub_pd(x, lower), slack, _CMP_GT_OQ),
                                      _mm256_cmp_pd(_mm256_sub_pd(upper, x), slack, _CMP_GT_OQ));
  const __m256d exact = _mm256_cmp_pd(slack, zero, _CMP_EQ_OQ);
  const __m256d between = _mm256_and_pd(_mm256_cmp_pd(x, lower, _CMP_GE_OQ), _mm256_cmp_pd(x, upper, _CMP_LT_OQ));
  const __m256d in_reach = _mm256_cmp_pd(_mm256_and_pd(x, magnitude_bits), _mm256_set1_pd(0x1p40), _CMP_LT_OQ);
  const __m256d proven = _mm256_and_pd(in_reach, _mm256_or_pd(clear, _mm256_and_pd(exact, between)));
  if (_mm256_movemask_pd(proven) != 0xf) return false;
  alignas(32) double voxels[4];
  _mm256_store_pd(voxels, at);
  for (int c = 0; c < 3; ++c) voxel.at[c] = static_cast<std::int64_t>(voxels[c]);
  const __m256d on_face = _mm256_and_pd(exact, _mm256_cmp_pd(x, lower, _CMP_EQ_OQ));
  voxel.on_face = static_cast<unsigned>(_mm256_movemask_pd(on_face)) & 7u;
  return true;
}
#endif

// The filter in vector registers where the build targets AVX2 and FMA, else the portable form.
// (A ray locates twice at its clip and once at most descents; on a level set's first-active
// rays the vector form saves 4.4% of a ray's instructions, callgrind.)
inline bool locate_voxel_quickly(const Line& line, const Instant& instant, double time,
                                 InstantVoxel& voxel) {
#if defined(__AVX2__) && defined(__FMA__)
  return locate_voxel_quickly_avx2(line, instant, time, voxel);
#else
  return locate_voxel_quickly_portable(line, instant, time, voxel);
#endif
}

// locate_voxel axis by axis, where the filter of all three at once declined: on each, the
// filter alone, else the exact signs. Out of line, so that the common path keeps its
// registers.
CELLDDA_COLD inline InstantVoxel locate_voxel_one_by_one(const Line& line, const Instant& instant,
                                                        double time, exact::PathCounts& counts) {
  constexpr std::int64_t reach = std::int64_t{1} << 34;
  InstantVoxel voxel;
  for (int c = 0; c < 3; ++c) {
    ++counts.locations;
    const PointEstimate estimate = point_estimate(line, instant, time, c);
    const std::int64_t guess = exact::index_guess(estimate.x, line.h);
    // The filter, as in locate(): the estimate farther than the slack from both faces of the
    // voxel it rounds into proves that voxel, with the point strictly inside it (what the
    // search below would find with two signs). Both faces are exact doubles.
    const double lower = static_cast<double>(guess) - line.h;
    if (estimate.x - lower > estimate.slack && (lower + 1) - estimate.x > estimate.slack) {
      voxel.at[c] = guess;
      continue;
    }
    // An exact estimate (no motion on the axis, or the crossing's own axis on its boundary)
    // is compared with the faces exactly; floor(x + h) may have rounded across one.
    if (estimate.slack == 0 && std::fabs(estimate.x) < 0x1p40) {
      std::int64_t k = guess;
      while (estimate.x < static_cast<double>(k) - line.h) --k;
      while (estimate.x >= static_cast<double>(k) + 1 - line.h) ++k;
      voxel.at[c] = k;
      if (estimate.x == static_cast<double>(k) - line.h) voxel.on_face |= 1u << c;
      continue;
    }
    // floor(x + h) is the largest k with x >= k - h.
    const exact::FaceIndex found =
        exact::face_index(-reach, reach, guess, [&](std::int64_t k) {
          return point_minus(line, instant, time, c, static_cast<double>(k) - line.h, counts);
        });
    voxel.at[c] = found.index;
    if (found.on_face) voxel.on_face |= 1u << c;
  }
  return voxel;
}

}  // namespace detail

/// The voxel at a finite instant (see InstantVoxel). The exact point must lie within 2^33 of
/// the lattice's origin (any point of an int32 box does). One division estimates the instant's
/// time for all three axes; the rounded point's voxel is proven by the filter alone on all
/// three at once when the point is clear of every face (or exactly between them), else axis by
/// axis, by the filter or the exact signs, with a search that the signs steer where the
/// filter's rounding was wild (cancellation in o + t d).
inline InstantVoxel locate_voxel(const Line& line, const Instant& instant,
                                 exact::PathCounts& counts) {
  const double time = detail::estimated_time(line, instant);
  InstantVoxel voxel;
  if (detail::locate_voxel_quickly(line, instant, time, voxel)) {
    counts.locations += 3;
    return voxel;
  }
  return detail::locate_voxel_one_by_one(line, instant, time, counts);
}

/// The voxel at a finite instant on all three axes, or the limit of its index just after or
/// just before it (see InstantVoxel).
inline std::array<std::int64_t, 3> voxel_at(const Line& line, const Instant& instant, Side side,
                                            exact::PathCounts& counts) {
  return locate_voxel(line, instant, counts).on(side, line);
}

/// The instant at which the run-length list passes from block `from` to block `to` (origins of
/// level `level`, consecutive entries of one list): any axis whose block changed crossed the
/// face between them then, all at the same instant. Moving + that face is the new block's
/// lower one, moving - the old block's.
/// The first changed axis is looked up, not searched for: which axis changed is the ray's
/// business, and a branch per axis on it mispredicts (every entry of a tree walk asks this).
inline Instant transition(const Line& line, const Index3& from, const Index3& to) {
  constexpr std::array<int, 8> first_axis_of{-1, 0, 1, 0, 2, 0, 1, 0};
  const unsigned changed = static_cast<unsigned>(from[0] != to[0]) |
                           static_cast<unsigned>(from[1] != to[1]) << 1 |
                           static_cast<unsigned>(from[2] != to[2]) << 2;
  const int a = first_axis_of[changed];
  if (a < 0) return {-1, std::numeric_limits<double>::quiet_NaN()};  // equal blocks: none
  const std::int32_t lower_face_of = std::max(to[a], from[a]);
  return {a, static_cast<double>(lower_face_of) - line.h};
}

}  // namespace celldda::tree
