// Exact mode (contract section 4): the run-length list is the exact traversal and every
// crossing time is correctly rounded in the ray's precision.
//
// Invariant (the CGAL way: crossing times are fractions, compared by cross-multiplying, never
// divided): the crossing of axis a at boundary B is the exact fraction (B - o_a) / d_a, its
// numerator held exactly as a two_sum pair. Each axis keeps RN_T of its next crossing.
// Rounding is monotone, so a strictly smaller rounded time is a strictly earlier crossing;
// only equal rounded times need the exact comparison, which is a fraction comparison with a
// two_product fast path and the exact accumulator behind it.
#pragma once

#include <array>
#include <cmath>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/path_counts.hpp"
#include "celldda/exact/rounded_quotient.hpp"
#include "celldda/run_length_dda.hpp"

namespace celldda {

/// The exact Crossings policy for RunLengthDDA.
template <class T>
class ExactCrossings {
 public:
  /// A crossing: its correctly rounded time and its exact numerator, boundary - origin. No
  /// default values: an iterator's set-up writes every crossing it holds.
  struct Crossing {
    T time;
    exact::TwoTerm distance;
  };

  explicit ExactCrossings(const Ray<T>& ray) {
    for (int a = 0; a < 3; ++a) {
      origin_[a] = ray.origin[a];
      direction_[a] = ray.direction[a];
      inverse_[a] = 1.0 / direction_[a];
    }
  }

  /// Axis a's crossing of `boundary`: RN_T((boundary - o_a) / d_a).
  CELLDDA_HOT_INLINE Crossing crossing(int a, double boundary) {
    const exact::TwoTerm distance = exact::two_sum(boundary, -origin_[a]);
    return {exact::round_quotient<T>(distance, direction_[a], inverse_[a], counts_), distance};
  }

  /// sign(t_x - t_y) for t = n / d: sign(n_x d_y - n_y d_x) * sign(d_x d_y).
  int compare(int a, const Crossing& x, int b, const Crossing& y) {
    ++counts_.tie_checks;
    const exact::TwoTerm nx = x.distance, ny = y.distance;
    const double dx = direction_[a], dy = direction_[b];
    const int orientation = (dx < 0) == (dy < 0) ? 1 : -1;
    if (nx.lo == 0 && ny.lo == 0) {
      // Both numerators are doubles: each cross product is an exact canonical pair.
      const exact::TwoTerm left = exact::two_product(nx.hi, dy);
      const exact::TwoTerm right = exact::two_product(ny.hi, dx);
      if (exact::product_is_exact(nx.hi, dy, left.hi) && exact::product_is_exact(ny.hi, dx, right.hi))
        return orientation * exact::compare(left, right);
    }
    return orientation * compare_exactly(nx, dy, ny, dx);
  }

  /// How often each exact decision needed its fallback.
  const exact::PathCounts& path_counts() const { return counts_; }

 private:
  CELLDDA_COLD int compare_exactly(exact::TwoTerm nx, double dy, exact::TwoTerm ny, double dx) {
    ++counts_.tie_fallbacks;
    exact::ExactAccumulator sum;
    sum.add_product(nx.hi, dy);
    sum.add_product(nx.lo, dy);
    sum.add_product(-ny.hi, dx);
    sum.add_product(-ny.lo, dx);
    return sum.sign();
  }

  std::array<double, 3> origin_{};
  std::array<double, 3> direction_{};
  std::array<double, 3> inverse_{};  // fl(1 / d), for the rounding's correction term
  exact::PathCounts counts_;
};

/// The exact traversal iterator: `ExactDDA<T> dda(ray, grid, span);`
/// then `while (dda.next(entry))`. trace() in trace.hpp does the validation and set-up.
template <class T>
using ExactDDA = RunLengthDDA<T, ExactCrossings<T>>;

}  // namespace celldda
