// The ray's line against a ball's bounding box in plain double with enclosing error bounds (the
// slab method of Kay and Kajiya, 1986, with each slab's time interval widened by its rounding
// bound): times `enter` <= T_in and `leave` >= T_out around the exact interval [T_in, T_out]
// in which the line is in the closed box. A quick sufficient test that a ball misses a ray's
// segment follows (the segment misses the box); it never rejects a ball the segment meets, and
// what it cannot reject goes to sphere_entry's exact path, which also takes from the times
// which ends of the segment lie surely outside the box (sphere_hit.hpp).
//
// For an axis with d_a != 0, the segment is inside the slab [c_a - r, c_a + r] for t between
// (c_a - r - o_a) / d_a and (c_a + r - o_a) / d_a. Each is computed as fl(n v), n =
// fl(fl(c_a -+ r) - o_a) and v = fl(1 / d_a) (one division for the axis, not three). With
// u = 2^-53 and M_a = |c_a| + r + |o_a|, the two subtractions err by at most u (|c_a| + r) +
// u ((1 + u)(|c_a| + r) + |o_a|) <= (2u + u^2) M_a, so |n| <= (1 + 2u + u^2) M_a; v and the
// product each round by a factor within u of 1, so fl(n v) is within (2u + u^2) |n| / |d_a| of
// n / d_a, and the endpoint within (2u + u^2)(2 + 2u + u^2) M_a / |d_a| < 5u M_a / |d_a| of the
// exact one. The widened endpoint fl(e -+ w) rounds once more, by at most u (|e| + w) with
// |e| <= (1 + 5u) M_a / |d_a|, so a widening w >= 6.1u M_a / |d_a| keeps the exact endpoint
// inside. The widening used, w = fl(M_a fl(2^-50 |v|)) with M_a summed in double (2^-50 |v| is
// exact), is at least (1 - u)^4 8u M_a / |d_a|, which is more. No step underflows or
// overflows in sphere_hit.hpp's domain: every ray and centre input is 0 or of magnitude in
// [2^-60, 2^60], and the radius is 0 or in [2^-112, 2^61] (a ball's radius, or the enclosing
// radius of a centre with a tail, sphere_hit.hpp), so every operand is a multiple of 2^-164,
// every nonzero sum is at least 2^-164 and below 2^63, |v| lies in [2^-60, 2^60], 2^-50 |v|
// M_a >= 2^-274 and a product n v lies in [2^-224, 2^123]: far from the subnormals and from
// overflow, so each rounding is within u.
// For an axis with d_a == 0, the segment stays at o_a: it misses the slab when |o_a - c_a| > r.
// g = fl(|o_a - c_a|) is at most (1 + u) |o_a - c_a|, so fl(g (1 - 2^-52)) <= g (1 - 2^-52)(1 + u)
// <= (1 - u) g <= |o_a - c_a|, and fl(g (1 - 2^-52)) > r proves the miss.
// The widened intervals enclose the exact ones, so their intersection [enter, leave] encloses
// [T_in, T_out], and an empty intersection of it and [t0, t1] (compared exactly, as doubles)
// proves the exact intersection empty.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "celldda/ray.hpp"

namespace celldda::points {

/// Where the ray's line (every t, not only [t0, t1]) is in a ball's closed bounding box.
struct BoxTimes {
  /// An axis with d == 0 whose coordinate is surely outside the box's slab: the line misses.
  bool beside = false;
  /// At most the exact time T_in at which the line enters the box (-inf: no axis bounds it).
  double enter = -std::numeric_limits<double>::infinity();
  /// At least the exact time T_out at which it leaves (+inf: no axis bounds it).
  double leave = std::numeric_limits<double>::infinity();
};

/// The line's times in the box of the ball about `center` of `radius` (the header's
/// derivation). The inputs must be in sphere_hit.hpp's domain.
inline BoxTimes box_times(const Ray<double>& ray, const std::array<double, 3>& center,
                          double radius) {
  BoxTimes box;
  for (int a = 0; a < 3; ++a) {
    const double o = ray.origin[a], d = ray.direction[a], c = center[a], r = radius;
    if (d == 0) {
      box.beside = box.beside || std::fabs(o - c) * (1 - 0x1p-52) > r;
      continue;
    }
    const double inverse = 1 / d;
    const double widening = (std::fabs(c) + r + std::fabs(o)) * (std::fabs(inverse) * 0x1p-50);
    const double enter = (c - r - o) * inverse, leave = (c + r - o) * inverse;
    box.enter = std::max(box.enter, std::min(enter, leave) - widening);
    box.leave = std::min(box.leave, std::max(enter, leave) + widening);
  }
  return box;
}

/// True only when the segment t in [t0, t1] surely misses the box of `box`: false says
/// nothing.
inline bool box_surely_missed(const Ray<double>& ray, const BoxTimes& box) {
  return box.beside || std::max(ray.t0, box.enter) > std::min(ray.t1, box.leave);
}

/// True only when the segment o + t d, t in [t0, t1], surely misses the closed ball: its
/// bounding box is missed even after widening every rounded bound (the header's derivation).
/// False says nothing. The inputs must be in sphere_hit.hpp's domain.
inline bool box_surely_missed(const Ray<double>& ray, const std::array<double, 3>& center,
                              double radius) {
  return box_surely_missed(ray, box_times(ray, center, radius));
}

}  // namespace celldda::points
