// Test support: rays at the ends of the floating-point range, built from a few plain numbers
// so that the gate's corpus (oracle/gate/gate_corpus.cpp) and the property generators
// (props/generators.cpp) draw the same classes, each from its own random source:
//  - far origins (|o| up to 2^62 in double) brought back into the index range by a huge t:
//    boundary - origin is inexact there, so every crossing takes the two-term paths;
//  - subnormal directions over t up to T's largest value: quotients beyond the corrected
//    rounding's range, so the exact midpoint search decides them;
//  - near-ties whose cross products underflow or overflow (near_tie_ray): exact mode must
//    not trust two_product there.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/ray.hpp"

namespace celldda::testing {

/// `value` moved `steps` times by nextafter in T, down for negative steps.
template <class T>
T stepped(T value, int steps) {
  const T toward = steps > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
  for (int k = steps < 0 ? -steps : steps; k > 0; --k) value = std::nextafter(value, toward);
  return value;
}

/// The ray with direction d whose exact point at t0 is within an ulp of o of `target`: o =
/// RN_T(target - t0 d), far out when t0 is huge; t1 is t0 moved `ulps` >= 0 steps up.
template <class T>
Ray<T> far_origin_ray(const std::array<T, 3>& d, const std::array<double, 3>& target, T t0, int ulps) {
  Ray<T> ray;
  ray.direction = d;
  for (int a = 0; a < 3; ++a)
    ray.origin[a] = static_cast<T>(target[a] - static_cast<double>(t0) * static_cast<double>(d[a]));
  ray.t0 = t0;
  ray.t1 = stepped(t0, ulps);
  return ray;
}

/// How far near_tie_ray's cross products are from the representable range.
enum class ProductRange : std::uint8_t {
  underflow,            ///< node boundary 0, origins near 2^-1000, directions near 2^-100
  subnormal_direction,  ///< cell boundaries +-1/2, directions near 2^-1073, t near 2^1020
  overflow,             ///< node boundary 0, origins near 2^41, directions near 2^984
};

/// A double ray whose axes x and y cross their boundary at rounded-equal but different
/// times: x at n_x / d_x = 3/2 S, y at n_y / d_y = (3/2 + 1/(2e)) S when `y_later`, else
/// (3/2 - 1/(2e)) S, with n_y = (3e +- 1) / 2 scaled. `e` must be odd in (2^52, 2^54 / 3),
/// so that n_y is an integer below 2^53 and the two times are within half an ulp. The cross
/// products n_x d_y and n_y d_x differ by a relative 2^-54 and round to the same subnormal,
/// zero or inf. `y_down` makes y cross downward (a mixed-sign pair); `shift` (-16..16) moves
/// the scales without leaving the range; the third axis z stays at `z` (d_z = 0).
inline Ray<double> near_tie_ray(ProductRange range, std::uint64_t e, bool y_later, bool y_down,
                                int shift, double z) {
  const double b = static_cast<double>((3 * e + (y_later ? 1 : -1)) / 2);
  const double ed = static_cast<double>(e);
  // x: n_x = 3 2^p, d_x = 2^(q+1); y: n_y = b 2^(p-k), d_y = e 2^(q-k).
  int p = 0, q = 0, k = 0;
  double boundary = 0, t1 = 0;
  switch (range) {
    case ProductRange::underflow: p = -1000 + shift, q = -100 + shift, k = 52; break;
    case ProductRange::subnormal_direction: p = -54, q = -1074 + (shift < 0 ? -shift : shift) / 4, k = 0; break;
    case ProductRange::overflow: p = 40 + shift / 4, q = 986 - shift / 4, k = 52; break;
  }
  if (range == ProductRange::subnormal_direction) boundary = 0.5;
  const double time = std::ldexp(1.5, p - q);
  Ray<double> ray;
  ray.origin = {boundary - std::ldexp(3.0, p), 0, z};
  ray.direction = {std::ldexp(1.0, q + 1), std::ldexp(ed, q - k), 0};
  const double n_y = std::ldexp(b, p - k);
  // Moving down, y crosses the boundary below: -1/2 for cells, 0 for nodes.
  ray.origin[1] = y_down ? -boundary + n_y : boundary - n_y;
  if (y_down) ray.direction[1] = -ray.direction[1];
  if (range == ProductRange::overflow) {
    // t a few thousand ulps either side: the points stay within a few cells of 0.
    ray.t0 = stepped(time, -4096);
    t1 = stepped(time, 4096);
  } else {
    ray.t0 = 0;
    t1 = 2 * time;  // the next boundaries are crossed only at t near 1 / d: far beyond
  }
  ray.t1 = t1;
  return ray;
}

}  // namespace celldda::testing
