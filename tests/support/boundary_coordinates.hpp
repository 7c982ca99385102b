// Test support: index-space coordinates concentrated where point traversals go wrong, shared by
// the point adapters' tests.
#pragma once

#include <array>
#include <random>

namespace celldda::testing {

/// The default distances from a boundary.
inline constexpr std::array<double, 6> fine_offsets{0, 0x1p-40, -0x1p-40, 0x1p-20, -0x1p-20, 0.25};

/// An index-space coordinate near the boundaries that matter: half-integers (cell boundaries),
/// the cell boundaries of leaves (7.5, -0.5, -8.5, ...), integers, or anywhere; near ones lie
/// one of `offsets` away.
inline double boundary_index_coordinate(std::mt19937_64& random,
                                        const std::array<double, 6>& offsets = fine_offsets) {
  std::uniform_int_distribution<int> half_steps(-12, 12), kind(0, 5);
  std::uniform_real_distribution<double> anywhere(-6, 6);
  switch (kind(random)) {
    case 0: return anywhere(random);
    case 1: return (random() % 2 ? 7.5 : -8.5) + offsets[random() % 6];
    default: return half_steps(random) * 0.5 + offsets[random() % 6];
  }
}

}  // namespace celldda::testing
