// Test support for world space: seeded random axis-aligned maps and world rays, the library's
// world lists, and the check against the oracle's own world traversal (exact rationals).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <CGAL/Exact_rational.h>

#include "celldda/world/axis_map.hpp"
#include "celldda/world/world_dda.hpp"
#include "celldda_oracle/exact_range.hpp"
#include "celldda_oracle/oracle.hpp"
#include "celldda_oracle/rounding.hpp"
#include "support/trace_list.hpp"

namespace celldda::testing {

/// A map that must be valid (the test's own choice of components).
inline world::AxisMap axis_map(const std::array<double, 3>& translation,
                               const std::array<double, 3>& scale) {
  world::AxisMap map;
  if (world::AxisMap::make(translation, scale, map) != world::MapError::none) std::abort();
  return map;
}

/// Random anisotropic maps whose boundaries are rarely doubles: scales such as 0.1, 1/3, 2.5 or
/// anything in [0.05, 20] (negative one time in eight), translations such as 0.3 or anything.
inline world::AxisMap random_map(std::mt19937_64& random) {
  std::uniform_int_distribution<int> pick(0, 7);
  std::uniform_real_distribution<double> any(0.05, 20), shift(-50, 50);
  std::array<double, 3> scale{}, translation{};
  for (int a = 0; a < 3; ++a) {
    const double choices[] = {0.1, 1.0 / 3, 2.5, 0.3, any(random), any(random), 1e-3, 777.7};
    scale[a] = choices[pick(random)] * (pick(random) == 0 ? -1 : 1);
    const double shifts[] = {0.3, 0, shift(random), shift(random), -0.7, 12.34, shift(random), 1e-3};
    translation[a] = shifts[pick(random)];
  }
  return axis_map(translation, scale);
}

/// A world ray near the map's index origin: origin T + s u (rounded) for u in [-20, 20], or T
/// itself (then crossings of boundaries at integer u tie across axes when the direction is
/// s times small integers); direction s v for v random or small integers; t around [0, 2].
template <class T>
Ray<T> random_world_ray(std::mt19937_64& random, const world::AxisMap& map) {
  std::uniform_real_distribution<double> u(-20, 20), v(-8, 8), t(-0.5, 2);
  std::uniform_int_distribution<int> pick(0, 3), small(-2, 2);
  Ray<T> ray;
  const bool at_origin = pick(random) == 0, lattice = pick(random) == 0;
  bool moving = false;
  while (!moving) {
    for (int a = 0; a < 3; ++a) {
      const double s = map.scale()[a], tr = map.translation()[a];
      ray.origin[a] = static_cast<T>(at_origin ? tr : tr + s * u(random));
      ray.direction[a] = static_cast<T>(s * (lattice ? small(random) : v(random)));
      moving = moving || ray.direction[a] != 0;
    }
  }
  ray.t0 = pick(random) == 0 ? T(0) : static_cast<T>(t(random));
  ray.t1 = pick(random) == 0 ? ray.t0 : static_cast<T>(ray.t0 + std::fabs(t(random)) * 2);
  if (lattice && pick(random) < 2) {  // integer times: on the boundaries when the origin is T
    ray.t0 = T(0);
    ray.t1 = T(3);
  }
  return ray;
}

/// An index-space ray carried to world space: origin T + s o and direction s d, rounded.
template <class T>
Ray<T> to_world(const Ray<T>& index, const world::AxisMap& map) {
  Ray<T> ray = index;
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = static_cast<T>(map.translation()[a] + map.scale()[a] * double(index.origin[a]));
    ray.direction[a] = static_cast<T>(map.scale()[a] * double(index.direction[a]));
  }
  return ray;
}

/// The library's flat exact world list.
template <class T>
TracedList<T> world_list(const Ray<T>& ray, const world::AxisMap& map, Grid grid,
                         std::uint64_t max_entries = 1u << 16) {
  TracedList<T> list;
  list.result = world::trace_world(ray, map, grid, max_entries,
                                   [&](const Entry<T>& e) { list.entries.push_back(e); });
  return list;
}

template <class T>
T rounded(const CGAL::Exact_rational& t) {
  if constexpr (sizeof(T) == 4) return oracle::round_to_float(t);
  else return oracle::round_to_double(t);
}

inline oracle::WorldMap oracle_map(const world::AxisMap& map) {
  return {map.translation(), map.scale()};
}

/// The ray as the oracle's eight numbers, widened exactly.
template <class T>
std::array<double, 8> numbers(const Ray<T>& r) {
  return {double(r.origin[0]), double(r.origin[1]), double(r.origin[2]), double(r.direction[0]),
          double(r.direction[1]), double(r.direction[2]), double(r.t0), double(r.t1)};
}

/// "" when `list` is the oracle's world list of the ray (same rejection, same cells, times its
/// exact times correctly rounded, compared as values: the exact time 0 has no sign), else the
/// first difference.
template <class T>
std::string differs_from_oracle(const TracedList<T>& list, const Ray<T>& ray,
                                const world::AxisMap& map, Grid grid,
                                std::size_t max_entries = 1u << 16) {
  const oracle::Answer expected = oracle::trace_world(numbers(ray), oracle_map(map), grid, max_entries);
  const std::string where = " for ray " + ray_text(ray) + " scale " +
                            std::to_string(map.scale()[0]) + " " + std::to_string(map.scale()[1]) +
                            " " + std::to_string(map.scale()[2]);
  if (expected.error != list.result.error)
    return std::string("rejection ") + describe(list.result.error) + " against the oracle's " +
           describe(expected.error) + where;
  if (expected.truncated != list.result.truncated || expected.entries.size() != list.entries.size())
    return "lengths " + std::to_string(list.entries.size()) + " against the oracle's " +
           std::to_string(expected.entries.size()) + where;
  for (std::size_t i = 0; i < list.entries.size(); ++i) {
    const Entry<T>& e = list.entries[i];
    const oracle::ExactEntry& x = expected.entries[i];
    if (e.ijk != x.ijk || !(e.t_enter == rounded<T>(x.t_enter)) || !(e.t_exit == rounded<T>(x.t_exit)))
      return "entry " + std::to_string(i) + ": " + to_text(std::vector<Entry<T>>{e}) +
             " against the oracle's " +
             to_text(std::vector<Entry<T>>{{x.ijk, rounded<T>(x.t_enter), rounded<T>(x.t_exit)}}) + where;
  }
  return "";
}

}  // namespace celldda::testing
