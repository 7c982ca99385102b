// The boundary crossings of one axis in increasing t, generated one at a time so that a ray
// cut at the cap costs no more than the part that is listed. Internal to the oracle.
#pragma once

#include <cstdint>

#include <gmpxx.h>

#include "axis_lattice.hpp"

namespace celldda::oracle {

/// The times t in [t0, t1] at which x(t) is on a boundary that it goes on to cross, or has
/// just crossed: for d > 0 the lower boundaries of blocks i0+1 .. i1 (in (t0, t1]), for d < 0
/// those of blocks i0 .. i1+1 (in [t0, t1)), where i0 and i1 are the indices at t0 and t1.
/// Between two consecutive times the index of this axis cannot change.
class AxisCrossings {
 public:
  AxisCrossings(const AxisLattice& axis, std::int64_t index_at_t0, std::int64_t index_at_t1);

  bool empty() const { return remaining_ == 0; }

  /// How many times are left.
  std::uint64_t size() const { return remaining_; }

  /// The earliest time not yet popped. Requires !empty().
  const mpq_class& front() const { return next_; }

  /// Drops the front time. Requires !empty().
  void pop() {
    if (--remaining_ != 0) next_ += spacing_;
  }

 private:
  std::uint64_t remaining_;
  mpq_class next_;
  mpq_class spacing_;
};

}  // namespace celldda::oracle
