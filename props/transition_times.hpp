// Exact times of a listed traversal, recomputed from its index steps alone: the step from one
// entry to the next says which axes crossed which boundaries, and the crossing of boundary B
// by axis a happens at the exact rational (B - o_a) / d_a. No oracle code is involved, so the
// properties built on this check the library's list against the contract directly.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <gmpxx.h>

#include "celldda/ray.hpp"

namespace celldda::props {

/// A step between two consecutive entries.
struct Transition {
  unsigned plus_axes = 0;    ///< bit a: axis a moved up (d_a > 0 needed)
  unsigned minus_axes = 0;   ///< bit a: axis a moved down
  bool simultaneous = true;  ///< every moved axis crossed at the same exact time
  mpq_class time;            ///< that time (the first moved axis's, when not simultaneous)
};

/// The exact value of a float or double.
template <class T>
mpq_class exact_value(T v) {
  return mpq_class(static_cast<double>(v));
}

/// The step from block `from` to block `to` (block origins at grid.level); nullopt when some
/// axis moved by other than one block, or against its direction, or not at all (no step).
template <class T>
std::optional<Transition> transition(const Ray<T>& ray, Grid grid, const Index3& from, const Index3& to);

}  // namespace celldda::props
