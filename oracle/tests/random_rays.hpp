// Seeded random rays for the oracle's self-checks, biased towards what makes a traversal
// hard: lattice-aligned origins, small-integer directions, ties, huge and tiny values.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "celldda/ray.hpp"

namespace celldda::oracle_test {

/// The seed of every random test: CELLDDA_ORACLE_SEED from the environment when set (to
/// replay a failure), else a fixed value. Never the clock. Printed on first use.
std::uint64_t test_seed();

/// A valid ray (finite, nonzero direction, t0 <= t1, indices well inside int32).
std::array<double, 8> random_ray(std::mt19937_64& rng);

/// A convention and a level, mostly small levels.
Grid random_grid(std::mt19937_64& rng);

}  // namespace celldda::oracle_test
