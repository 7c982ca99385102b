#include "random_rays.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace celldda::oracle_test {
namespace {

int pick(std::mt19937_64& rng, int count) {
  return std::uniform_int_distribution<int>(0, count - 1)(rng);
}

double uniform(std::mt19937_64& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

/// A multiple of 1/4 in [-limit, limit]: on node boundaries (integers), cell boundaries
/// (half-integers) and between.
double quarter(std::mt19937_64& rng, int limit) {
  return std::uniform_int_distribution<int>(-4 * limit, 4 * limit)(rng) / 4.0;
}

double random_origin(std::mt19937_64& rng) {
  switch (pick(rng, 6)) {
    case 0:
    case 1: return uniform(rng, -6, 6);
    case 2:
    case 3: return quarter(rng, 6);
    case 4: return static_cast<float>(uniform(rng, -6, 6));                   // a float's few bits
    default: return (pick(rng, 2) == 0 ? 1 : -1) * 0x1p30 + quarter(rng, 4);  // huge
  }
}

double random_direction(std::mt19937_64& rng) {
  switch (pick(rng, 8)) {
    case 0: return 0.0;
    case 1: return -0.0;
    case 2:
    case 3:
    case 4: return std::uniform_int_distribution<int>(-3, 3)(rng);  // ties galore
    case 5: return uniform(rng, -2, 2);
    case 6: return std::ldexp(uniform(rng, -1, 1), -1060);  // subnormal
    default: return quarter(rng, 2);
  }
}

}  // namespace

std::uint64_t test_seed() {
  static const std::uint64_t seed = [] {
    const char* from_environment = std::getenv("CELLDDA_ORACLE_SEED");
    const std::uint64_t value = from_environment != nullptr
                                    ? std::strtoull(from_environment, nullptr, 0)
                                    : std::uint64_t{0x0dda5eed};
    std::cout << "random rays: seed " << value << " (set CELLDDA_ORACLE_SEED to change)\n";
    return value;
  }();
  return seed;
}

std::array<double, 8> random_ray(std::mt19937_64& rng) {
  std::array<double, 8> ray{};
  for (int a = 0; a < 3; ++a) ray[a] = random_origin(rng);
  do {
    for (int a = 3; a < 6; ++a) ray[a] = random_direction(rng);
  } while (ray[3] == 0 && ray[4] == 0 && ray[5] == 0);
  const bool lattice_times = pick(rng, 2) == 0;
  ray[6] = lattice_times ? quarter(rng, 2) : uniform(rng, -2, 2);
  switch (pick(rng, 10)) {
    case 0: ray[7] = ray[6]; break;
    default: ray[7] = ray[6] + (lattice_times ? std::abs(quarter(rng, 3)) : uniform(rng, 0, 3));
  }
  return ray;
}

Grid random_grid(std::mt19937_64& rng) {
  Grid grid;
  grid.convention = pick(rng, 2) == 0 ? Convention::cell : Convention::node;
  switch (pick(rng, 8)) {
    case 0:
    case 1:
    case 2: grid.level = 0; break;
    case 3:
    case 4: grid.level = 1; break;
    case 5: grid.level = 2; break;
    case 6: grid.level = 3; break;
    default: grid.level = static_cast<unsigned>(pick(rng, static_cast<int>(max_level) + 1));
  }
  return grid;
}

}  // namespace celldda::oracle_test
