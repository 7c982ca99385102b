// Exact facts about a listed traversal, recomputed in rationals from the ray and the list
// alone: the block that holds the exact point at a given t, and what each step between two
// entries means (which axes crossed which boundaries, and when: boundary B is crossed by axis
// a at (B - o_a) / d_a). No oracle code is involved, so the properties built on these check
// the library's list against the contract directly.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <optional>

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

/// The block origin (grid.level, grid.convention) that holds the exact point o + t d.
template <class T>
Index3 block_at(const Ray<T>& ray, Grid grid, const mpq_class& t);

/// The step from block `from` to block `to` (block origins at grid.level); nullopt when some
/// axis moved by other than one block, or against its direction, or not at all (no step).
template <class T>
std::optional<Transition> transition(const Ray<T>& ray, Grid grid, const Index3& from,
                                     const Index3& to);

}  // namespace celldda::props
