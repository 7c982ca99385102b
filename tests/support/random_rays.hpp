// Test support: seeded random rays that land on the hard places often: lattice origins,
// small-integer directions (through edges and corners), zero components, t0 == t1.
// Values are multiples of 2^-20 below 2^10, so translations by integers stay exact.
#pragma once

#include <cmath>
#include <random>

#include "celldda/ray.hpp"

namespace celldda::testing {

class RandomRays {
 public:
  explicit RandomRays(std::uint64_t seed) : random_(seed) {}

  template <class T>
  Ray<T> next() {
    Ray<T> ray;
    bool moving = false;
    while (!moving) {
      for (int a = 0; a < 3; ++a) {
        ray.origin[a] = static_cast<T>(coordinate());
        ray.direction[a] = static_cast<T>(direction());
        moving = moving || ray.direction[a] != 0;
      }
    }
    ray.t0 = static_cast<T>(pick(4) == 0 ? 0.0 : std::ldexp(std::round(uniform(-8, 8) * 16), -4));
    ray.t1 = pick(8) == 0 ? ray.t0 : static_cast<T>(ray.t0 + std::ldexp(std::round(uniform(0, 24) * 64), -6));
    return ray;
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
  double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(random_); }
  // On the 1/2 lattice, on the 1/8 lattice, or anywhere on the 2^-20 grid.
  double coordinate() {
    const double x = uniform(-20, 20);
    switch (pick(3)) {
      case 0: return std::round(x * 2) / 2;
      case 1: return std::round(x * 8) / 8;
      default: return std::ldexp(std::round(std::ldexp(x, 20)), -20);
    }
  }
  // A small integer (zero included), or anything on the 2^-20 grid.
  double direction() {
    if (pick(2) == 0) return pick(7) - 3;
    return std::ldexp(std::round(std::ldexp(uniform(-4, 4), 20)), -20);
  }

  std::mt19937_64 random_;
};

}  // namespace celldda::testing
