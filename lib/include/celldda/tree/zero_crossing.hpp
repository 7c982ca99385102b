// The first zero crossing of a level set along a ray (contract section 9): NanoVDB's
// ZeroCrossing semantics (active voxels compared with the value where the clipped ray starts)
// on the exact voxel list, so without its misses (OpenVDB #1846), and a refinement of the hit
// inside the crossing interval with a derived bound. A visitor over TreeDDA: allocation-free,
// early exit, and as thread-safe as the other queries.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda/tree/tree_dda.hpp"
#include "celldda/tree/tree_view.hpp"
#include "celldda/validate.hpp"

namespace celldda::tree {

/// How a zero-crossing query ended.
enum class CrossingOutcome : std::uint8_t {
  missed,        ///< the ray was rejected (`error` says why) or does not meet the tree's bounds
  found,         ///< an active voxel whose value's sign is opposite to the start value's
  none,          ///< no such voxel on the ray
  start_zero,    ///< the start value is +0 or -0: no sign to differ from, nothing searched
  start_nan,     ///< the start value is NaN: likewise
};

/// A voxel on the flat list and its value.
template <class T, class Value>
struct ValuedEntry {
  ActiveEntry<T> entry{};
  Value value{};
};

/// What first_zero_crossing says about one ray. `start_*` is set unless the outcome is
/// missed; `crossing` when found; `before` when found and has_before.
template <class T, class Value>
struct ZeroCrossing {
  CrossingOutcome outcome = CrossingOutcome::missed;
  RayError error = RayError::none;
  Index3 start_ijk{};     ///< the first voxel of the ray clipped to the tree's bounds
  T t_start = 0;          ///< the time the clipped ray starts (the start voxel's t_enter)
  Value start_value{};    ///< v0: that voxel's value, active or not
  ValuedEntry<T, Value> crossing{};  ///< the first active voxel with sign(v) = -sign(v0)
  bool has_before = false;
  ValuedEntry<T, Value> before{};    ///< the last active voxel before it with sign(v0)
};

/// The sign a zero crossing compares: +1 above zero, -1 below, 0 for +-0 and NaN (neither).
template <class Value>
int strict_sign(Value v) {
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

/// The value of the voxel ijk, active or not: a walk from the root with probe() and value().
template <class View>
typename View::Value value_at(const View& view, const Index3& ijk) {
  static_assert(has_values_v<View>, "value_at needs a view with values (a scalar grid)");
  typename View::Handle node = view.root();
  for (int k = 0; k < View::depth; ++k) {
    const unsigned level = view.block_log2(k);
    Index3 origin{};
    for (int a = 0; a < 3; ++a)
      origin[a] = static_cast<std::int32_t>(block_of(ijk[a], level) * (std::int64_t{1} << level));
    typename View::Handle child{};
    if (view.probe(k, node, origin, child) != NodeState::child) return view.value(k, node, origin);
    node = child;
  }
  return view.value(View::depth, node, ijk);
}

namespace detail {

template <class T, class View>
struct CrossingSearch {
  static constexpr bool reads_values = true;
  using Value = typename View::Value;
  const View& view;
  ZeroCrossing<T, Value>& result;
  int sign0 = 0;

  bool start(const Index3& voxel, T t) {
    result.start_ijk = voxel;
    result.t_start = t;
    result.start_value = value_at(view, voxel);
    sign0 = strict_sign(result.start_value);
    if (sign0 != 0) {
      result.outcome = CrossingOutcome::none;
      return true;
    }
    result.outcome = result.start_value == result.start_value ? CrossingOutcome::start_zero
                                                              : CrossingOutcome::start_nan;
    return false;
  }
  bool active(const ActiveEntry<T>& e, const Value& v) {
    const int sign = strict_sign(v);
    if (sign == -sign0) {
      result.outcome = CrossingOutcome::found;
      result.crossing = {e, v};
      return false;
    }
    if (sign == sign0) {
      result.has_before = true;
      result.before = {e, v};
    }
    return true;
  }
  bool node(const NodeVisit<T>&) { return true; }
  bool gap() { return true; }
};

// The search along the ray's line on the lattice `line` (Line, or a world::WorldLine).
template <class T, class View, class LineT>
ZeroCrossing<T, typename View::Value> first_zero_crossing(const View& view, const Ray<T>& ray,
                                                          Convention convention,
                                                          const LineT& line) {
  static_assert(has_values_v<View>,
                "the zero crossing needs a view with values: a grid of scalar values (FloatGrid, "
                "DoubleGrid, a level set), not a mask, bool, vector or point grid");
  ZeroCrossing<T, typename View::Value> result;
  TreeDDA<T, View, LineT> dda(view, ray, convention, Tiles::expanded, line);
  result.error = dda.error();
  CrossingSearch<T, View> search{view, result};
  dda.run(search);
  return result;
}

}  // namespace detail

/// The first zero crossing along the ray (contract section 9): v0 is the value of the first
/// voxel of the ray clipped to the tree's bounds, active or not; the crossing is the first
/// *active* voxel of the flat list whose value has the strict sign opposite to v0's (values
/// +-0 and NaN have neither sign and never cross). Inactive voxels and tiles are passed over
/// whole and never compared. Needs a view with values (tree_view.hpp).
template <class T, class View>
ZeroCrossing<T, typename View::Value> first_zero_crossing(const View& view, const Ray<T>& ray,
                                                          Convention convention) {
  return detail::first_zero_crossing(view, ray, convention, Line::of(ray, convention));
}

/// A hit refined inside the crossing interval, and its bound.
struct RefinedHit {
  double t = 0;      ///< the hit time, in [s_a, s_b] (see refine_crossing)
  double bound = 0;  ///< the distance bound B (index-space voxel units)
};

/// Refines a found crossing by linear interpolation: sample a is the `before` voxel (or, when
/// there is none, the start voxel at t_start), sample b the crossing voxel, each at the
/// midpoint s of its rounded [t_enter, t_exit] (clamped into it); t = s_a + w (s_b - s_a) with
/// w = v_a / (v_a - v_b) in [0, 1] (the values have opposite signs), clamped to [s_a, s_b].
///
/// The bound (contract section 9): if v / s (s the voxel size) is within eps of a 1-Lipschitz
/// function phi of the index-space point (a signed distance in voxels) at each voxel's value
/// point (index (i, j, k): the cell's centre, the node's lower corner), then
/// |phi(o + t d)| <= eps + B, with, L = |d|,
///   B = R + L (s_b - s_a) + L (u_T m + 2^-49 (|s_a| + |s_b|)),
///   R = sqrt(3)/2 (cell) or sqrt(3) (node): the farthest a point of a voxel's closed box is
///       from its value point;
///   m = max |time| of the two chords, u_T = 2^-24 (float) or 2^-53 (double): a rounded chord
///       end is within u_T m of the exact one, so o + s d is within L u_T m of the voxel's box.
/// Derivation: f(t) = phi(o + t d) is L-Lipschitz; |f(s_i) - v_i/s| <= eps + R + L u_T m; the
/// line g through the two exact f(s_i) differs from f by at most L (s_b - s_a) between them
/// (both are L-Lipschitz and meet at the ends); the interpolated line is within eps + R + L u_T m
/// of g and is 0 at the exact t*; t is within 2^-50 (|s_a| + |s_b|) of t* after its few
/// roundings in double, costing L times that. B itself is rounded up by a factor (1 + 2^-48),
/// more than its dozen roundings of at most 2^-53 each.
template <class T, class Value>
RefinedHit refine_crossing(const ZeroCrossing<T, Value>& c, const Ray<T>& ray, Convention convention) {
  const auto midpoint = [](const ActiveEntry<T>& e) {
    const double lo = e.t_enter, hi = e.t_exit;
    return std::clamp(0.5 * lo + 0.5 * hi, lo, hi);
  };
  double s_a = 0, m = 0;
  double v_a = 0;
  if (c.has_before) {
    s_a = midpoint(c.before.entry);
    v_a = static_cast<double>(c.before.value);
    m = std::max(std::fabs(static_cast<double>(c.before.entry.t_enter)),
                 std::fabs(static_cast<double>(c.before.entry.t_exit)));
  } else {
    s_a = c.t_start;
    v_a = static_cast<double>(c.start_value);
    m = std::fabs(s_a);
  }
  const ActiveEntry<T>& e = c.crossing.entry;
  const double s_b = std::max(s_a, midpoint(e));
  const double v_b = static_cast<double>(c.crossing.value);
  m = std::max({m, std::fabs(static_cast<double>(e.t_enter)), std::fabs(static_cast<double>(e.t_exit))});
  const double w = v_a / (v_a - v_b);  // opposite signs: |v_a| <= |v_a - v_b|, so w in [0, 1]
  RefinedHit hit;
  hit.t = std::clamp(s_a + w * (s_b - s_a), s_a, s_b);
  double length2 = 0;
  for (int a = 0; a < 3; ++a) length2 += static_cast<double>(ray.direction[a]) * ray.direction[a];
  const double L = std::sqrt(length2);
  // sqrt(3) correctly rounded, one step up: above the real sqrt(3); halving is exact.
  const double root3 = std::nextafter(std::sqrt(3.0), std::numeric_limits<double>::infinity());
  const double R = convention == Convention::cell ? root3 / 2 : root3;
  const double u = sizeof(T) == 4 ? 0x1p-24 : 0x1p-53;
  hit.bound = (R + L * (s_b - s_a) + L * (u * m + 0x1p-49 * (std::fabs(s_a) + std::fabs(s_b)))) *
              (1 + 0x1p-48);
  return hit;
}

}  // namespace celldda::tree
