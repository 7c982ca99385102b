#include "celldda_oracle_points/sphere_reference.hpp"

#include <CGAL/CORE_Expr.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace celldda::oracle::points {
namespace {

using Real = CORE::Expr;  // exact: every comparison below is decided exactly

// |o + t d - c|^2 - r^2 = a t^2 - 2 b t + c, in exact numbers.
struct Quadratic {
  Real a, b, c;
};

Quadratic quadratic(const Ray<double>& ray, const Ball& ball) {
  Real a = 0, b = 0, c = -Real(ball.radius) * Real(ball.radius);
  for (int axis = 0; axis < 3; ++axis) {
    const Real d = ray.direction[axis];
    const Real center =
        Real(ball.center[axis]) + Real(ball.scale[axis]) * (Real(ball.voxel[axis]) + Real(ball.offset[axis]));
    const Real e = center - Real(ray.origin[axis]);
    a += d * d;
    b += d * e;
    c += e * e;
  }
  return {a, b, c};
}

Real value_at(const Quadratic& f, const Real& t) { return (f.a * t - 2 * f.b) * t + f.c; }

Real entry_time(const Ray<double>& ray, const Ball& ball) {
  const Quadratic f = quadratic(ray, ball);
  const Real t0 = ray.t0;
  if (value_at(f, t0) <= 0) return t0;
  return (f.b - CORE::sqrt(f.b * f.b - f.a * f.c)) / f.a;
}

bool has_even_significand(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & 1u) == 0;
}

}  // namespace

bool ball_meets_segment(const Ray<double>& ray, const Ball& ball) {
  const Quadratic f = quadratic(ray, ball);
  const Real t0 = ray.t0, t1 = ray.t1, vertex = f.b / f.a;
  const Real nearest = vertex < t0 ? t0 : (vertex > t1 ? t1 : vertex);
  return value_at(f, nearest) <= 0;
}

double approximate_entry_time(const Ray<double>& ray, const Ball& ball) {
  return entry_time(ray, ball).doubleValue();
}

bool is_rounded_entry_time(const Ray<double>& ray, const Ball& ball, double t) {
  if (!std::isfinite(t)) return false;
  const double inf = std::numeric_limits<double>::infinity();
  const Real exact = entry_time(ray, ball);
  const Real below = (Real(std::nextafter(t, -inf)) + Real(t)) / 2;
  const Real above = (Real(std::nextafter(t, inf)) + Real(t)) / 2;
  if (exact < below || exact > above) return false;
  if (exact == below || exact == above) return has_even_significand(t);
  return true;
}

int compare_entry_times(const Ray<double>& ray, const Ball& a, const Ball& b) {
  const Real ta = entry_time(ray, a), tb = entry_time(ray, b);
  return ta < tb ? -1 : (ta > tb ? 1 : 0);
}

}  // namespace celldda::oracle::points
