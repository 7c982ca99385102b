// The reference for the library's ray/sphere decisions (celldda/points/sphere_hit.hpp), in
// CGAL's CORE::Expr: exact real algebraic numbers with square roots, compared exactly. It
// shares no code with the library and follows another route: the ball meets the segment when
// the squared distance's minimum over [t0, t1] (at the vertex clamped into the range) is at
// most r^2, and the entry time is the number max(t0, (B - sqrt D) / A) itself, compared with
// other entry times and with the midpoints between doubles as numbers.
#pragma once

#include <array>

#include "celldda/ray.hpp"

namespace celldda::oracle::points {

/// A closed ball, in the coordinates of the rays it is tested with. Its centre is, per axis,
/// center + scale (voxel + offset) in exact arithmetic: a point a grid stores as a voxel and
/// an offset, through the grid's axis-aligned map (contract section 13); with scale zero, the
/// double `center` itself.
struct Ball {
  std::array<double, 3> center{};
  double radius = 0;
  std::array<double, 3> scale{};
  std::array<double, 3> voxel{};
  std::array<double, 3> offset{};
};

/// Whether some point o + t d, t in [t0, t1], lies in the closed ball.
bool ball_meets_segment(const Ray<double>& ray, const Ball& ball);

/// The smallest such t (the ball must meet the segment), to double precision: for messages.
double approximate_entry_time(const Ray<double>& ray, const Ball& ball);

/// Whether t is the entry time rounded to nearest, ties to even (the ball must meet it).
bool is_rounded_entry_time(const Ray<double>& ray, const Ball& ball, double t);

/// The exact sign of entry(a) - entry(b) along one ray that meets both balls.
int compare_entry_times(const Ray<double>& ray, const Ball& a, const Ball& b);

}  // namespace celldda::oracle::points
