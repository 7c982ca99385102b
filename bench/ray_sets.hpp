// The benchmarks' ray sets, the same for every implementation and made from an explicit seed
// (never the clock):
//   long   random directions through empty space, about 10^4 entries a ray: the cost of a step;
//   short  about 8 entries a ray: set-up dominates;
//   hard   the adversarial cases of contract section 3, built in the ray's own precision.
// A float set of long or short rays is the double set rounded to float; the hard set is drawn
// in each precision so that its "a few ulps from a boundary" means ulps of that precision.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "celldda/ray.hpp"
#include "celldda/validate.hpp"
#include "random.hpp"

namespace celldda::bench {

enum class RaySet : std::uint8_t { long_rays, short_rays, hard_rays };
inline constexpr std::array<RaySet, 3> all_ray_sets{RaySet::long_rays, RaySet::short_rays,
                                                    RaySet::hard_rays};

constexpr const char* ray_set_name(RaySet set) {
  switch (set) {
    case RaySet::long_rays: return "long";
    case RaySet::short_rays: return "short";
    case RaySet::hard_rays: return "hard";
  }
  return "unknown";
}

/// The seed used when none is given; every report prints the seed it used.
inline constexpr std::uint64_t default_seed = 20240605;

/// The ray-set flags every benchmark program takes: --seed=N and --quick. True when `arg` was
/// one of them (and is now in `seed` or `quick`).
inline bool read_ray_set_flag(const char* arg, std::uint64_t& seed, bool& quick) {
  if (std::strncmp(arg, "--seed=", 7) == 0) {
    seed = std::strtoull(arg + 7, nullptr, 0);
    return true;
  }
  if (std::strcmp(arg, "--quick") == 0) {
    quick = true;
    return true;
  }
  return false;
}

/// The cap every implementation runs under: above every exact list in these sets (usable()
/// keeps each ray below 2 * 10^4 crossings), and a bound on the baselines, which need not
/// stop by themselves.
inline constexpr std::uint64_t max_entries = std::uint64_t{1} << 16;

/// How many rays a set holds; `quick` is a smaller set for a fast check.
inline std::size_t ray_count(RaySet set, bool quick) {
  switch (set) {
    case RaySet::long_rays: return quick ? 8 : 32;
    case RaySet::short_rays: return quick ? 1024 : 4096;
    case RaySet::hard_rays: return quick ? 192 : 640;
  }
  return 0;
}

namespace detail {

inline std::array<double, 3> direction_in_ball(Random& random) {
  for (;;) {
    const std::array<double, 3> d{random.uniform(-1, 1), random.uniform(-1, 1),
                                  random.uniform(-1, 1)};
    const double norm2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (norm2 <= 1 && norm2 > 1e-4) return d;
  }
}

/// A ray from a random origin in [-1000, 1000)^3 in a random direction, long enough to cross
/// about `crossings` boundaries (entries are crossings + 1, less a diagonal jump now and then).
template <class T>
Ray<T> through_empty_space(Random& random, double crossings) {
  Ray<T> ray;
  const std::array<double, 3> d = direction_in_ball(random);
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = static_cast<T>(random.uniform(-1000, 1000));
    ray.direction[a] = static_cast<T>(d[a]);
  }
  ray.t0 = 0;
  ray.t1 = static_cast<T>(crossings / (std::fabs(d[0]) + std::fabs(d[1]) + std::fabs(d[2])));
  return ray;
}

/// The adversarial rays, one kind at a time.
template <class T>
class HardRays {
 public:
  explicit HardRays(Random& random) : random_(random) {}

  /// The i-th ray of the set: the kinds in a fixed rotation, one long ray in sixteen.
  Ray<T> make(std::size_t i) {
    switch (i % 16) {
      case 0: case 6: return lattice_ties();
      case 1: case 7: case 12: return near_boundaries();
      case 2: case 11: return random_near_boundaries();
      case 3: case 13: return huge_coordinates();
      case 4: return tiny_directions();
      case 5: case 14: return on_boundary_planes();
      case 8: return empty_range();
      case 9: return ends_on_crossings();
      case 10: return scaled();
      default: return long_ties();
    }
  }

 private:
  // Integer k or half-integer k + 1/2 for |k| <= 8: a boundary of one convention or the other.
  T lattice() {
    const double k = random_.integer(-8, 8);
    return static_cast<T>(random_.chance(0.5) ? k + 0.5 : k);
  }

  T nudged(T value, int ulps) {
    const T toward = ulps > 0 ? std::numeric_limits<T>::infinity()
                              : -std::numeric_limits<T>::infinity();
    for (int n = 0; n < std::abs(ulps); ++n) value = std::nextafter(value, toward);
    return value;
  }

  // A lattice value 1 to 3 ulps off, or on it.
  T near_lattice() {
    const int ulps = random_.integer(1, 3) * (random_.chance(0.5) ? 1 : -1);
    return random_.chance(0.7) ? nudged(lattice(), ulps) : lattice();
  }

  // Small-integer directions pass through edges and corners at the same instants.
  std::array<T, 3> small_integer_direction() {
    for (;;) {
      std::array<T, 3> d{};
      for (T& c : d) c = static_cast<T>(random_.integer(-3, 3));
      if (d[0] != 0 || d[1] != 0 || d[2] != 0) return d;
    }
  }

  std::array<T, 3> random_direction() {
    const std::array<double, 3> d = direction_in_ball(random_);
    return {static_cast<T>(d[0]), static_cast<T>(d[1]), static_cast<T>(d[2])};
  }

  // Down to the smallest subnormal: 1 / d overflows and crossings are far beyond t1.
  T tiny() {
    const T choices[] = {std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::min(),
                         static_cast<T>(0x1p-60), std::numeric_limits<T>::epsilon()};
    const T value = choices[random_.integer(0, 3)];
    return random_.chance(0.5) ? value : -value;
  }

  Ray<T> with(const std::array<T, 3>& origin, const std::array<T, 3>& direction, T t0, T t1) {
    return Ray<T>{origin, direction, t0, t1};
  }

  std::array<T, 3> lattice_origin() { return {lattice(), lattice(), lattice()}; }
  std::array<T, 3> near_lattice_origin() { return {near_lattice(), near_lattice(), near_lattice()}; }
  T length(double longest) { return static_cast<T>(random_.uniform(1, longest)); }

  Ray<T> lattice_ties() {
    const T lengths[] = {1, 2, 3.5, 16};
    return with(lattice_origin(), small_integer_direction(), 0, lengths[random_.integer(0, 3)]);
  }

  Ray<T> near_boundaries() {
    const std::array<T, 3> d = random_.chance(0.5) ? small_integer_direction() : random_direction();
    return with(near_lattice_origin(), d, 0, length(64));
  }

  // A t0 off the lattice: o + t0 d rounds, which moves a recipe's start.
  Ray<T> random_near_boundaries() {
    const T t0 = static_cast<T>(random_.uniform(-4, 4));
    return with(near_lattice_origin(), random_direction(), t0, t0 + length(64));
  }

  // Up to 2^30, on or a few ulps (of that magnitude) off a boundary; in float a half-integer
  // that large is already rounded to an integer.
  Ray<T> huge_coordinates() {
    std::array<T, 3> origin{};
    for (T& c : origin) {
      const double sign = random_.chance(0.5) ? 1 : -1;
      c = static_cast<T>(sign * std::ldexp(1.0, random_.integer(20, 30)) + static_cast<double>(lattice()));
      if (random_.chance(0.7)) c = nudged(c, random_.integer(1, 3) * (random_.chance(0.5) ? 1 : -1));
    }
    const std::array<T, 3> d = random_.chance(0.5) ? small_integer_direction() : random_direction();
    return with(origin, d, 0, length(100));
  }

  Ray<T> tiny_directions() {
    std::array<T, 3> d = random_.chance(0.5) ? small_integer_direction() : random_direction();
    d[random_.integer(0, 2)] = tiny();
    if (random_.chance(0.3)) d[random_.integer(0, 2)] = tiny();
    return with(near_lattice_origin(), d, 0, length(64));
  }

  // Zero direction components (either sign) with the origin exactly on a boundary there.
  Ray<T> on_boundary_planes() {
    std::array<T, 3> d = random_.chance(0.5) ? small_integer_direction() : random_direction();
    std::array<T, 3> origin = near_lattice_origin();
    const int flat = random_.integer(0, 2);
    d[flat] = random_.chance(0.5) ? T(0) : -T(0);
    origin[flat] = lattice();
    if (random_.chance(0.3)) {
      const int other = (flat + 1) % 3;
      d[other] = random_.chance(0.5) ? T(0) : -T(0);
      origin[other] = lattice();
    }
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) d[(flat + 2) % 3] = 1;
    return with(origin, d, 0, length(64));
  }

  // t0 == t1, on a boundary or near one.
  Ray<T> empty_range() {
    const T t = random_.chance(0.5) ? static_cast<T>(random_.integer(0, 4)) / 2 : nudged(T(0.5), 1);
    return with(lattice_origin(), small_integer_direction(), t, t);
  }

  // Lattice origin and integer direction: at integer t every coordinate is on a boundary, so
  // both ends sit exactly on crossings, t0 negative half the time.
  Ray<T> ends_on_crossings() {
    const T t0 = static_cast<T>(random_.integer(-4, 2));
    return with(lattice_origin(), small_integer_direction(), t0,
                t0 + static_cast<T>(random_.integer(1, 8)));
  }

  // Direction times 2^s, times times 2^-s: the same exact traversal at another scale.
  Ray<T> scaled() {
    Ray<T> ray = lattice_ties();
    const int s = std::is_same_v<T, float> ? random_.integer(-20, 20) : random_.integer(-40, 40);
    for (T& c : ray.direction) c = std::ldexp(c, s);
    ray.t0 = std::ldexp(ray.t0, -s);
    ray.t1 = std::ldexp(ray.t1, -s);
    return ray;
  }

  // About 16000 crossings with ties all the way: the recipes' accumulated times drift.
  Ray<T> long_ties() {
    const std::array<T, 3> d = small_integer_direction();
    const double speed = std::fabs(d[0]) + std::fabs(d[1]) + std::fabs(d[2]);
    return with(lattice_origin(), d, 0, static_cast<T>(16000 / speed));
  }

  Random& random_;
};

// Valid in both conventions and short enough for max_entries.
template <class T>
bool usable(const Ray<T>& ray) {
  for (Convention c : {Convention::cell, Convention::node}) {
    VoxelSpan span;
    exact::PathCounts counts;
    if (validate(ray, c, span, counts) != RayError::none) return false;
  }
  double crossings = 0;
  for (int a = 0; a < 3; ++a)
    crossings += std::fabs(static_cast<double>(ray.direction[a])) * (static_cast<double>(ray.t1) - ray.t0);
  return crossings < 20000;
}

}  // namespace detail

/// The rays of `set` in precision T for `seed`: ray_count(set, quick) of them.
template <class T>
std::vector<Ray<T>> make_ray_set(RaySet set, std::uint64_t seed, bool quick) {
  // Each set has its own stream, so the sets do not shift when one of them changes.
  Random random(seed ^ (0x632be59bd9b4e019u * (static_cast<std::uint64_t>(set) + 1)));
  const std::size_t count = ray_count(set, quick);
  std::vector<Ray<T>> rays;
  rays.reserve(count);
  detail::HardRays<T> hard(random);
  for (std::size_t i = 0; rays.size() < count; ++i) {
    Ray<T> ray;
    switch (set) {
      case RaySet::long_rays: ray = detail::through_empty_space<T>(random, 1e4); break;
      case RaySet::short_rays: ray = detail::through_empty_space<T>(random, 7); break;
      case RaySet::hard_rays: ray = hard.make(i); break;
    }
    if (detail::usable(ray)) rays.push_back(ray);
  }
  return rays;
}

}  // namespace celldda::bench
