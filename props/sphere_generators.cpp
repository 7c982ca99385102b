#include "sphere_generators.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "celldda/exact/error_free.hpp"
#include "generators.hpp"

namespace celldda::points {

void showValue(const Sphere& sphere, std::ostream& os) {
  char line[200];
  std::snprintf(line, sizeof line, "centre %a %a %a radius %a", sphere.center[0],
                sphere.center[1], sphere.center[2], sphere.radius);
  os << line;
}

}  // namespace celldda::points

namespace celldda::props {
namespace {

using points::Sphere;
using Vector = std::array<double, 3>;

rc::Gen<std::int64_t> in_range(std::int64_t low, std::int64_t high) {
  return rc::gen::resize(rc::kNominalSize, rc::gen::inRange<std::int64_t>(low, high + 1));
}

rc::Gen<double> centre_coordinate() {
  return rc::gen::weightedOneOf<double>({
      {3, integer_or_half<double>(8)},
      {2, beside_integer_or_half<double>(8)},
      {1, uniform_value<double>(8)},
  });
}

// 2^-60 to 2^-1 (tiny, some with random low bits), quarters up to 6, or uniform below 4.
rc::Gen<double> radius() {
  return rc::gen::weightedOneOf<double>({
      {2, rc::gen::map(in_range(1, 60), [](std::int64_t e) { return std::ldexp(1.0, -int(e)); })},
      {1, rc::gen::exec([] {
         const auto e = int(*in_range(1, 55));
         return std::ldexp(1.0 + std::ldexp(double(*in_range(0, (1 << 20) - 1)), -20), -e);
       })},
      {3, rc::gen::map(in_range(1, 24), [](std::int64_t k) { return double(k) / 4; })},
      {2, rc::gen::map(in_range(1, std::int64_t{1} << 40),
                       [](std::int64_t k) { return std::ldexp(double(k), -38); })},
  });
}

// x (1 + k 2^-52): a few ulps either way, or (1 +- 2^-j): a relative nudge down to 2^-50.
rc::Gen<double> nudge_factor() {
  return rc::gen::weightedOneOf<double>({
      {2, rc::gen::just(1.0)},
      {2, rc::gen::map(in_range(-4, 4), [](std::int64_t k) { return 1 + double(k) * 0x1p-52; })},
      {2, rc::gen::exec([] {
         return 1 + double(*rc::gen::element(-1, 1)) * std::ldexp(1.0, -int(*in_range(8, 50)));
       })},
  });
}

Vector along(const Vector& from, const Vector& d, double s) {
  return {from[0] + s * d[0], from[1] + s * d[1], from[2] + s * d[2]};
}

// An integer vector perpendicular to d: d x e_k for the axis k where |d_k| is smallest.
Vector perpendicular(const Vector& d) {
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(d[a]) < std::fabs(d[k])) k = a;
  Vector e{0, 0, 0};
  e[k] = 1;
  return {d[1] * e[2] - d[2] * e[1], d[2] * e[0] - d[0] * e[2], d[0] * e[1] - d[1] * e[0]};
}

Ray<double> nearly_tangent(const Sphere& s) {
  const Vector d = *integer_ratio_direction<double>();
  const Vector n = perpendicular(d);
  const double scale = s.radius / std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) *
                       *nudge_factor();
  const Vector touch = along(s.center, n, scale);  // about r from the centre, off the line
  const double reach = double(*in_range(1, 40)) / 4;
  return {along(touch, d, -reach), d, 0, 2 * reach};
}

Ray<double> through_centre(const Sphere& s) {
  const Vector d = *integer_ratio_direction<double>();
  const double reach = double(*in_range(1, 40)) / 4;
  Vector origin = along(s.center, d, -reach);
  for (double& x : origin) x *= *nudge_factor();
  return {origin, d, double(*in_range(-8, 8)) / 4, reach * 2};
}

Ray<double> from_surface(const Sphere& s) {
  Vector origin = s.center;
  const int axis = int(*in_range(0, 2));
  origin[axis] += *rc::gen::element(-1.0, 1.0) * s.radius * *nudge_factor();
  return {origin, *integer_ratio_direction<double>(), 0, double(*in_range(0, 16)) / 4};
}

Ray<double> aimed(const Sphere& s) {
  const Vector origin{*centre_coordinate(), *centre_coordinate(), *centre_coordinate()};
  Vector d;
  for (int a = 0; a < 3; ++a)
    d[a] = s.center[a] + double(*in_range(-8, 8)) / 4 * s.radius - origin[a];
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) d[0] = 1;
  return {origin, d, 0, double(*in_range(0, 12)) / 8};
}

// c' = 2 o - c on every axis the ray does not move along: the same distance from the line
// and the same projection on it, so the same entry. Where that is inexact, `first` itself.
Sphere mirror_image(const Ray<double>& ray, const Sphere& first) {
  Sphere mirrored = first;
  for (int a = 0; a < 3; ++a) {
    if (ray.direction[a] != 0) continue;
    const exact::TwoTerm twice = exact::two_sum(ray.origin[a], ray.origin[a]);
    const exact::TwoTerm image = exact::two_sum(twice.hi, -first.center[a]);
    if (twice.lo != 0 || image.lo != 0) return first;
    mirrored.center[a] = image.hi;
  }
  return mirrored;
}

}  // namespace

rc::Gen<Sphere> boundary_sphere() {
  return rc::gen::exec([] {
    return Sphere{{*centre_coordinate(), *centre_coordinate(), *centre_coordinate()}, *radius()};
  });
}

rc::Gen<Ray<double>> ray_for_sphere(const Sphere& sphere) {
  return rc::gen::exec([sphere] {
    switch (*in_range(0, 5)) {
      case 0:
      case 1: return nearly_tangent(sphere);
      case 2: return through_centre(sphere);
      case 3: return from_surface(sphere);
      default: return aimed(sphere);
    }
  });
}

rc::Gen<Sphere> second_sphere(const Ray<double>& ray, const Sphere& first) {
  const rc::Gen<Sphere> same = rc::gen::just(first);
  const rc::Gen<Sphere> other_radius = rc::gen::exec([first] {
    return Sphere{first.center, first.radius * *nudge_factor()};
  });
  const rc::Gen<Sphere> about_the_ray = rc::gen::exec([ray] {
    const double tau = ray.t0 + (ray.t1 - ray.t0) * double(*in_range(0, 8)) / 8;
    const double r = *radius();
    Vector centre = along(ray.origin, ray.direction, tau);
    for (double& x : centre) x += double(*in_range(-2, 2)) / 4 * r;  // |offset| < r
    return Sphere{centre, r};
  });
  const int moving_axes =
      (ray.direction[0] != 0) + (ray.direction[1] != 0) + (ray.direction[2] != 0);
  if (moving_axes != 1)
    return rc::gen::weightedOneOf<Sphere>({{1, same}, {2, other_radius}, {3, about_the_ray}});
  return rc::gen::weightedOneOf<Sphere>({{1, same},
                                         {2, other_radius},
                                         {3, about_the_ray},
                                         {4, rc::gen::just(mirror_image(ray, first))}});
}

}  // namespace celldda::props
