// The exact invariances of the ray/sphere decisions, as a list of transformed copies of one
// query (one ray and its balls): every axis flip, every axis permutation, translations by
// integer vectors and scaling by powers of two. Each maps the ray's points and the balls
// alike, so hit, inside-at-t0, the entry time and the order of entries are unchanged. A copy
// is kept only where every transformed double is exact and inside the query's domain.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "celldda/exact/error_free.hpp"
#include "celldda/points/sphere_hit.hpp"

namespace celldda::points::testing {

/// One ray with the balls it is asked about, and how it was made from the original.
struct Query {
  Ray<double> ray;
  std::vector<Sphere> spheres;
  std::string how = "as written";
};

namespace detail {

inline bool in_query_domain(const Query& q) {
  for (const Sphere& s : q.spheres)
    if (check_sphere_query(q.ray, s) != SphereError::none) return false;
  return true;
}

// x + k where that sum is exact, else NaN (which the domain check then refuses).
inline double exact_sum(double x, double k) {
  const exact::TwoTerm s = exact::two_sum(x, k);
  return s.lo == 0 ? s.hi : std::nan("");
}

template <class Map>
Query mapped(const Query& q, const std::string& how, Map map_point) {
  Query out = q;
  out.how = how;
  map_point(out.ray.origin, true);
  map_point(out.ray.direction, false);
  for (Sphere& s : out.spheres) map_point(s.center, true);
  return out;
}

}  // namespace detail

/// The original and its transformed copies that stay exact and in the domain.
inline std::vector<Query> invariant_variants(const Query& original) {
  std::vector<Query> variants;
  const auto keep = [&](const Query& q) {
    if (detail::in_query_domain(q)) variants.push_back(q);
  };
  keep(original);
  for (int mask = 1; mask < 8; ++mask)
    keep(detail::mapped(original, "flip mask " + std::to_string(mask),
                        [&](std::array<double, 3>& v, bool) {
                          for (int a = 0; a < 3; ++a)
                            if (mask & (1 << a)) v[a] = -v[a];
                        }));
  std::array<int, 3> order{0, 1, 2};
  while (std::next_permutation(order.begin(), order.end()))
    keep(detail::mapped(original,
                        "axes " + std::to_string(order[0]) + std::to_string(order[1]) +
                            std::to_string(order[2]),
                        [&](std::array<double, 3>& v, bool) {
                          const std::array<double, 3> old = v;
                          for (int a = 0; a < 3; ++a) v[a] = old[order[a]];
                        }));
  const std::array<std::array<double, 3>, 3> shifts{{{3, -7, 1}, {-1024, 2048, -5}, {1e6, 0, -1e6}}};
  for (const std::array<double, 3>& shift : shifts)
    keep(detail::mapped(original, "translated", [&](std::array<double, 3>& v, bool point) {
      if (point)
        for (int a = 0; a < 3; ++a) v[a] = detail::exact_sum(v[a], shift[a]);
    }));
  for (double scale : {0x1p-7, 0x1p-1, 0x1p3, 0x1p20}) {
    Query q = detail::mapped(original, "scaled by " + std::to_string(scale),
                             [&](std::array<double, 3>& v, bool) {
                               for (double& x : v) x *= scale;
                             });
    for (Sphere& s : q.spheres) s.radius *= scale;
    keep(q);
  }
  return variants;
}

}  // namespace celldda::points::testing

namespace celldda::points::testing {

/// The ray o + t (d 2^k), t in [t0 2^-k, t1 2^-k]: the same points at times scaled by 2^-k,
/// so every entry time is scaled by 2^-k exactly (rounding commutes with powers of two).
inline Ray<double> time_scaled(const Ray<double>& ray, int k) {
  Ray<double> out = ray;
  for (double& d : out.direction) d = std::ldexp(d, k);
  out.t0 = std::ldexp(ray.t0, -k);
  out.t1 = std::ldexp(ray.t1, -k);
  return out;
}

}  // namespace celldda::points::testing
