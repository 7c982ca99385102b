// Tree traversal of world-space rays through an axis-aligned map (contract section 10): the
// lattice line TreeDDA walks (WorldLine, with the exact instants of instant.hpp on world
// boundaries W(m) = T + s m), and the tree queries for a world ray. An instant {axis, m} is the
// exact instant at which the ray meets the world plane of index-space boundary m on that axis.
//
// The tree walk is the index-space one: it never rounds a world boundary, so its invariant
// carries over with "the flat exact traversal" read as trace_world(): every active voxel is
// reported with the times, bit for bit, that the flat exact world traversal gives it.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/path_counts.hpp"
#include "celldda/ray.hpp"
#include "celldda/tree/instant.hpp"
#include "celldda/tree/tree_queries.hpp"
#include "celldda/tree/zero_crossing.hpp"
#include "celldda/validate.hpp"
#include "celldda/world/axis_map.hpp"
#include "celldda/world/world_dda.hpp"
#include "celldda/world/world_exact.hpp"

namespace celldda::world {

/// A world-space ray's line on the lattice of an axis-aligned map: TreeDDA's LineT.
struct WorldLine {
  std::array<WorldAxis, 3> axes{};
  double h = 0;  ///< index = floor(u + h) of the index-space coordinate u
  AxisMap map;

  template <class T>
  static WorldLine of(const Ray<T>& ray, Convention convention, const AxisMap& lattice) {
    return {axes_of(ray, lattice), index_offset(convention), lattice};
  }

  /// The flat iterator's crossings on this lattice.
  template <class T>
  using Crossings = WorldCrossings<T>;

  template <class T>
  WorldCrossings<T> crossings(const Ray<T>& ray) const {
    return WorldCrossings<T>(ray, map);
  }

  /// The sign with which axis a's index moves along the ray.
  int index_direction(int a) const { return axes[a].index_direction(); }

  /// For an axis that does not move: whether its index-space coordinate lies in
  /// [lower, upper), decided exactly.
  bool stays_within(int a, double lower, double upper, exact::PathCounts& counts) const {
    const int orientation = axes[a].scale > 0 ? 1 : -1;
    return orientation * point_minus_boundary(axes[a], 0, lower, counts) >= 0 &&
           orientation * point_minus_boundary(axes[a], 0, upper, counts) < 0;
  }
};

namespace detail {

// sign(x_c(t*) - W_c(w)) at the crossing t* = N_a / d_a of W_a(m), c != a:
// sign(d_a) sign((o_c - T_c - s_c w) d_a + N_a d_c), in the exact accumulator.
CELLDDA_COLD inline int crossing_point_minus(const WorldLine& line, int a, double m, int c,
                                             double w, exact::PathCounts& counts) {
  ++counts.location_fallbacks;
  const WorldAxis& crossing = line.axes[a];
  const WorldAxis& axis = line.axes[c];
  const exact::TwoTerm boundary = exact::two_product(axis.scale, w);
  exact::ExactAccumulator sum;
  sum.add_product(axis.origin, crossing.direction);
  sum.add_product(-axis.translation, crossing.direction);
  sum.add_product(-boundary.hi, crossing.direction);
  sum.add_product(-boundary.lo, crossing.direction);
  add_numerator_times(sum, crossing, m, axis.direction);
  return sign_of(crossing.direction) * sum.sign();
}

// The rounded time of a crossing instant, |q - t*| <= 2.01 u |q| + 2^-1074 (u = 2^-53): the
// numerator's pair is within u |hi| + 3.01 u^2 |N| of N, and the division rounds once.
inline double estimated_time(const WorldLine& line, const tree::Instant& instant) {
  const WorldAxis& crossing = line.axes[instant.axis];
  return approximate_numerator(crossing, instant.value).hi / crossing.direction;
}

// The exact sign of x_c - W_c(w) at a finite instant; `time` is the instant's value, or its
// estimated_time() for a crossing.
//
// Filter for a crossing (a, m), c != a, d_c != 0: with q = estimated_time() and
// x = fma(q, d_c, o_c), |x - x_c(t*)| <= u |x| + 2.01 u |q d_c| + 2^-1074 |d_c| + 2^-1075, and
// y = fma(s_c, w, T_c) is within u |y| + 2^-1075 of W_c(w). slack = fl(4u (|x| + |q| |d_c| +
// |y|)) + fl(2^-1073 (|d_c| + 2)) exceeds their sum despite its own roundings (a factor
// (1 - u)^5 against the margin of 4u over 2.01u, the 2^-1073 term twice the underflow terms),
// so fl(x - y) > slack proves the sign by monotone rounding, and symmetrically.
inline int point_minus(const WorldLine& line, const tree::Instant& instant, double time, int c,
                       double w, exact::PathCounts& counts) {
  const WorldAxis& axis = line.axes[c];
  if (axis.direction == 0) return point_minus_boundary(axis, 0, w, counts);
  if (instant.axis < 0) return point_minus_boundary(axis, time, w, counts);
  const int a = instant.axis;
  const double m = instant.value;
  // On its own axis the point is on W_a(m): W_a(m) - W_a(w) = s_a (m - w), and m - w is exact
  // (multiples of 1/2 below 2^36).
  if (c == a) return sign_of(axis.scale) * sign_of(m - w);
  const double q = time;
  const double x = std::fma(q, axis.direction, axis.origin);
  const double y = std::fma(axis.scale, w, axis.translation);
  const double slack = (std::fabs(x) + std::fabs(q) * std::fabs(axis.direction) + std::fabs(y)) *
                           0x1p-51 +
                       (std::fabs(axis.direction) + 2) * 0x1p-1073;
  const double gap = x - y;
  if (gap > slack) return 1;
  if (gap < -slack) return -1;
  return crossing_point_minus(line, a, m, c, w, counts);
}

}  // namespace detail

/// tree::rounded_time for world instants: a value itself, a crossing's time RN(t*).
inline double rounded_time(const WorldLine& line, const tree::Instant& instant,
                           exact::PathCounts& counts) {
  if (instant.axis < 0) return instant.value;
  const WorldAxis& axis = line.axes[instant.axis];
  return round_crossing<double>(axis, instant.value, 1.0 / axis.direction, counts);
}

/// tree::compare for world instants, given their rounded_time()s: sign(t_x - t_y) exactly.
/// Values may be infinite.
inline int compare(const WorldLine& line, const tree::Instant& x, double x_time,
                   const tree::Instant& y, double y_time, exact::PathCounts& counts) {
  // Rounding is monotone: different correctly rounded doubles decide; equal ones need exactness.
  if (x_time != y_time) return x_time < y_time ? -1 : 1;
  if (x.axis < 0 && y.axis < 0) return 0;
  // An infinite value beyond a crossing whose time rounds to the same infinity.
  if (x.axis < 0 && std::isinf(x.value)) return x.value < 0 ? -1 : 1;
  if (y.axis < 0 && std::isinf(y.value)) return y.value < 0 ? 1 : -1;
  ++counts.tie_checks;
  ++counts.tie_fallbacks;
  if (x.axis < 0) return -compare_crossing_value(line.axes[y.axis], y.value, x.value);
  if (y.axis < 0) return compare_crossing_value(line.axes[x.axis], x.value, y.value);
  return compare_crossings(line.axes[x.axis], x.value, line.axes[y.axis], y.value);
}

/// tree::compare for world instants: sign(t_x - t_y) exactly. Values may be infinite.
inline int compare(const WorldLine& line, const tree::Instant& x, const tree::Instant& y,
                   exact::PathCounts& counts) {
  return compare(line, x, rounded_time(line, x, counts), y, rounded_time(line, y, counts), counts);
}

/// tree::round_instant for world instants: the same rounding as WorldCrossings::crossing, so
/// the same bits as the flat world traversal.
template <class T>
T round_instant(const WorldLine& line, const tree::Instant& instant, exact::PathCounts& counts) {
  if (instant.axis < 0) return static_cast<T>(instant.value);
  const WorldAxis& axis = line.axes[instant.axis];
  return round_crossing<T>(axis, instant.value, 1.0 / axis.direction, counts);
}

/// tree::locate_voxel for world instants: the voxel at a finite instant, exactly, with the axes
/// on which the point lies on its voxel's lower face. The index must lie within 2^34 of 0 (any
/// voxel of an int32 box does).
inline tree::InstantVoxel locate_voxel(const WorldLine& line, const tree::Instant& instant,
                                       exact::PathCounts& counts) {
  const double time = instant.axis < 0 ? instant.value : detail::estimated_time(line, instant);
  constexpr std::int64_t reach = std::int64_t{1} << 34;
  tree::InstantVoxel voxel;
  for (int c = 0; c < 3; ++c) {
    ++counts.locations;
    const WorldAxis& axis = line.axes[c];
    // As in index space, on u: floor(u + h) is the largest k with u >= k - h, with u's order
    // that of x turned by the sign of the scale.
    const int orientation = axis.scale > 0 ? 1 : -1;
    double u = instant.value;
    if (instant.axis != c) {
      const double t = axis.direction == 0 ? 0 : time;
      u = (std::fma(t, axis.direction, axis.origin) - axis.translation) / axis.scale;
    }
    const exact::FaceIndex found =
        exact::face_index(-reach, reach, exact::index_guess(u, line.h), [&](std::int64_t k) {
          return orientation *
                 detail::point_minus(line, instant, time, c, static_cast<double>(k) - line.h, counts);
        });
    voxel.at[c] = found.index;
    if (found.on_face) voxel.on_face |= 1u << c;
  }
  return voxel;
}

/// tree::voxel_at for world instants.
inline std::array<std::int64_t, 3> voxel_at(const WorldLine& line, const tree::Instant& instant,
                                            tree::Side side, exact::PathCounts& counts) {
  return locate_voxel(line, instant, counts).on(side, line);
}

/// tree::transition for world instants: the faces are index-space boundaries either way.
inline tree::Instant transition(const WorldLine& line, const Index3& from, const Index3& to) {
  tree::Line index;
  index.h = line.h;
  return tree::transition(index, from, to);
}

}  // namespace celldda::world

namespace celldda::tree {

/// for_each_active for a ray in world coordinates through the axis-aligned map `map`: the
/// entries are index-space voxels (or tiles) with the exact times of their world boxes.
template <class T, class View, class Sink>
QueryResult for_each_active(const View& view, const world::AxisMap& map, const Ray<T>& ray,
                            Convention convention, Tiles tiles, Sink&& sink) {
  return detail::for_each_active(view, ray, convention, world::WorldLine::of(ray, convention, map),
                                 tiles, sink);
}

/// for_each_cell for a ray in world coordinates through `map`.
template <class T, class View, class Sink>
QueryResult for_each_cell(const View& view, const world::AxisMap& map, const Ray<T>& ray,
                          Convention convention, Sink&& sink) {
  return detail::for_each_cell(view, ray, convention, world::WorldLine::of(ray, convention, map),
                               sink);
}

/// first_active for a ray in world coordinates through `map`.
template <class T, class View>
std::optional<ActiveEntry<T>> first_active(const View& view, const world::AxisMap& map,
                                           const Ray<T>& ray, Convention convention,
                                           RayError* error = nullptr) {
  return detail::first_active(view, ray, convention, world::WorldLine::of(ray, convention, map),
                              error);
}

/// for_each_span for a ray in world coordinates through `map`.
template <class T, class View, class Sink>
QueryResult for_each_span(const View& view, const world::AxisMap& map, const Ray<T>& ray,
                          Convention convention, Sink&& sink) {
  return detail::for_each_span(view, ray, convention, world::WorldLine::of(ray, convention, map),
                               sink);
}

/// for_each_node for a ray in world coordinates through `map`.
template <class T, class View, class Sink>
QueryResult for_each_node(const View& view, const world::AxisMap& map, const Ray<T>& ray,
                          Convention convention, Sink&& sink) {
  return detail::for_each_node(view, ray, convention, world::WorldLine::of(ray, convention, map),
                               sink);
}

/// first_zero_crossing for a ray in world coordinates through `map`: the index-space voxels
/// and values of section 9's rule, with the exact times of their world boxes. (refine_crossing
/// and its bound are stated for index-space rays only.)
template <class T, class View>
ZeroCrossing<T, typename View::Value> first_zero_crossing(const View& view,
                                                          const world::AxisMap& map,
                                                          const Ray<T>& ray,
                                                          Convention convention) {
  return detail::first_zero_crossing(view, ray, convention,
                                     world::WorldLine::of(ray, convention, map));
}

}  // namespace celldda::tree
