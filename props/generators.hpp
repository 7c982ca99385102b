// RapidCheck generators aimed at the places a traversal breaks: integers and half-integers
// (node and cell boundaries) and values a few ulps beside them, huge coordinates where a
// float's ulp is 1/8 to 64, direction components from 1 down to the smallest subnormal and
// +-0, small-integer directions through edges and corners, long rays, t0 == t1, rays lying on
// boundary planes, mixed with plain uniform rays.
//
// Every generator draws at RapidCheck's nominal size, so the edges are in play from the first
// case, and shrinks toward zero and toward the simpler choice: a failure shrinks to a ray
// with few bits. Randomness comes only from RapidCheck's seed (RC_PARAMS, see README.md).
#pragma once

#include <rapidcheck.h>

#include <array>
#include <cstdint>

#include "celldda/ray.hpp"
#include "show.hpp"

namespace celldda::props {

// --- scalars -------------------------------------------------------------------------------

/// An integer in [-limit, limit], shrinking toward 0 (0, -1, 1, -2, 2, ...).
rc::Gen<std::int64_t> small_integer(std::int64_t limit);

/// k / 2 for |k| <= 2 limit: node boundaries (integers) and cell boundaries (half-integers).
template <class T>
rc::Gen<T> integer_or_half(int limit);

/// An integer or half-integer moved 1 to 4 steps of nextafter in T, either way.
template <class T>
rc::Gen<T> beside_integer_or_half(int limit);

/// +-[2^20, 2^30): an integer or half-integer there, or random low bits, rounded to T.
template <class T>
rc::Gen<T> huge_coordinate();

/// Uniform on [-limit, limit] (limit a power of two) on a 2^-52 limit grid, rounded to T.
template <class T>
rc::Gen<T> uniform_value(double limit);

/// The T nearest to k / 10 for |k| <= 200: decimal input, where o + 1/2 often rounds (0.1f).
template <class T>
rc::Gen<T> decimal_value();

/// +-m 2^-e from 1 down to T's smallest subnormal; m is 1 or has random fraction bits.
template <class T>
rc::Gen<T> tiny_component();

/// +0.0 or -0.0.
template <class T>
rc::Gen<T> signed_zero();

// --- ray parts -----------------------------------------------------------------------------

/// An origin coordinate: any of the scalars above, mostly on or beside the lattice.
template <class T>
rc::Gen<T> coordinate();

/// A direction component: a small integer (0 included), +-0, tiny, uniform or k / 2^j.
template <class T>
rc::Gen<T> direction_component();

/// Integers in [-3, 3], not all zero: from a lattice origin such a ray passes exactly through
/// edges and corners, with mixed signs in about half the cases.
template <class T>
rc::Gen<std::array<T, 3>> integer_ratio_direction();

/// A nonzero direction: integer ratios, or a direction component on each axis.
template <class T>
rc::Gen<std::array<T, 3>> direction();

// --- rays (all valid: finite, nonzero direction, t0 <= t1, indices far inside int32) --------

/// Origin from coordinate(), direction(), a t range up to 32 long.
template <class T>
rc::Gen<Ray<T>> edge_ray();

/// A lattice origin, an integer-ratio direction and a t range on quarters: ties everywhere.
template <class T>
rc::Gen<Ray<T>> corner_ray();

/// Every origin coordinate huge.
template <class T>
rc::Gen<Ray<T>> huge_ray();

/// A t range 128 to 1152 long: hundreds to thousands of entries.
template <class T>
rc::Gen<Ray<T>> long_ray();

/// An edge or corner ray with t0 == t1.
template <class T>
rc::Gen<Ray<T>> point_ray();

/// An edge or corner ray made to lie on one or two boundary planes: d = +-0 on those axes
/// and the origin on an integer or half-integer there.
template <class T>
rc::Gen<Ray<T>> boundary_plane_ray();

/// Plain uniform rays: origin in [-64, 64], direction in [-1, 1], t0 in [-4, 4], length <= 32.
template <class T>
rc::Gen<Ray<T>> uniform_ray();

/// |o| up to 2^62 (2^30 in float) brought back near the lattice's middle by t0 up to 2^62
/// (2^30), t1 0 to 3 ulps above (support/extreme_rays.hpp): boundary - origin is inexact, so
/// crossings take the two-term rounding paths.
template <class T>
rc::Gen<Ray<T>> far_origin_ray();

/// Direction components from T's smallest subnormal up to 2^digits of it, over t up to T's
/// largest value: quotients beyond the corrected rounding's range.
template <class T>
rc::Gen<Ray<T>> subnormal_direction_ray();

/// The mix the properties draw from: every kind above.
template <class T>
rc::Gen<Ray<T>> any_ray();

/// A coordinate o whose o + 1/2 rounds in T (decimal, huge, uniform, tiny values).
template <class T>
rc::Gen<T> offset_rounding_coordinate();

/// any_ray() with one or more origin coordinates from offset_rounding_coordinate(): the seed's
/// recipe o + 1/2 rounds on those axes.
template <class T>
rc::Gen<Ray<T>> offset_rounding_ray();

/// any_ray() with t0 and t1 moved onto a crossing time and 0 to 3 steps of nextafter in T
/// either way: crossings within a few ulps of the range's ends, where an approximate time
/// (fast mode's) falls outside [t0, t1] unless clamped. The crossings are of `grid`'s
/// boundaries; the two ends are swapped when they come out reversed.
template <class T>
rc::Gen<Ray<T>> near_end_crossing_ray(Grid grid);

/// Double near-ties whose cross products underflow or overflow (testing::near_tie_ray), the
/// axes permuted.
rc::Gen<Ray<double>> product_extreme_ray();

// --- grids ---------------------------------------------------------------------------------

/// Either convention; level 0 most often, OpenVDB's 3 and 7 often, any of 0..31 sometimes.
rc::Gen<Grid> grid();

}  // namespace celldda::props
