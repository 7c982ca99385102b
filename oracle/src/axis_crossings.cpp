#include "axis_crossings.hpp"

namespace celldda::oracle {

AxisCrossings::AxisCrossings(const AxisLattice& axis, std::int64_t index_at_t0,
                             std::int64_t index_at_t1)
    : remaining_(static_cast<std::uint64_t>(
          index_at_t1 >= index_at_t0 ? index_at_t1 - index_at_t0 : index_at_t0 - index_at_t1)) {
  if (remaining_ == 0) return;
  // Moving up, the first boundary met is the bottom of the next block; moving down, it is
  // the bottom of the current one. Boundaries are D apart in x, so D/|d| apart in t.
  next_ = axis.boundary_time(axis.direction_sign() > 0 ? index_at_t0 + 1 : index_at_t0);
  spacing_ = axis.boundary_spacing();
}

}  // namespace celldda::oracle
