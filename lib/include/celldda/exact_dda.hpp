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
  explicit ExactCrossings(const Ray<T>& ray) {
    for (int a = 0; a < 3; ++a) {
      origin_[a] = ray.origin[a];
      direction_[a] = ray.direction[a];
    }
  }

  /// RN_T((boundary - o_a) / d_a), and that crossing becomes axis a's current one.
  T time_of(int a, double boundary) {
    distance_[a] = exact::two_sum(boundary, -origin_[a]);
    return exact::round_quotient<T>(distance_[a], direction_[a], counts_);
  }

  /// Of the axes in `axes` (two or three, equal rounded times), those whose exact crossing
  /// times are the least.
  unsigned earliest(unsigned axes) {
    ++counts_.tie_checks;
    int best = axes & 1u ? 0 : 1;
    unsigned result = 1u << best;
    for (int a = best + 1; a < 3; ++a) {
      if (!(axes >> a & 1u)) continue;
      const int order = compare_crossings(a, best);
      if (order < 0) {
        best = a;
        result = 1u << a;
      } else if (order == 0) {
        result |= 1u << a;
      }
    }
    return result;
  }

  /// How often each exact decision needed its fallback.
  const exact::PathCounts& path_counts() const { return counts_; }

 private:
  // sign(t_a - t_b) for t = n / d: sign(n_a d_b - n_b d_a) * sign(d_a d_b).
  int compare_crossings(int a, int b) {
    const exact::TwoTerm na = distance_[a], nb = distance_[b];
    const double da = direction_[a], db = direction_[b];
    const int orientation = (da < 0) == (db < 0) ? 1 : -1;
    if (na.lo == 0 && nb.lo == 0) {
      // Both numerators are doubles: each cross product is an exact canonical pair.
      const exact::TwoTerm left = exact::two_product(na.hi, db);
      const exact::TwoTerm right = exact::two_product(nb.hi, da);
      if (exact::product_is_exact(na.hi, db, left.hi) && exact::product_is_exact(nb.hi, da, right.hi))
        return orientation * exact::compare(left, right);
    }
    ++counts_.tie_fallbacks;
    exact::ExactAccumulator sum;
    sum.add_product(na.hi, db);
    sum.add_product(na.lo, db);
    sum.add_product(-nb.hi, da);
    sum.add_product(-nb.lo, da);
    return orientation * sum.sign();
  }

  std::array<double, 3> origin_{};
  std::array<double, 3> direction_{};
  std::array<exact::TwoTerm, 3> distance_{};  // current boundary minus origin, exact
  exact::PathCounts counts_;
};

/// The exact traversal iterator: `ExactDDA<T> dda(ray, grid, span, ExactCrossings<T>(ray));`
/// then `while (dda.next(entry))`. trace() in trace.hpp does the validation and set-up.
template <class T>
using ExactDDA = RunLengthDDA<T, ExactCrossings<T>>;

}  // namespace celldda
