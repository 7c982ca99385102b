// The membership function c(t) of contract section 3, evaluated exactly. Internal.
#pragma once

#include <array>

#include <gmpxx.h>

#include "axis_lattice.hpp"
#include "celldda/ray.hpp"
#include "exact_ray.hpp"

namespace celldda::oracle {

/// c(t): the cell, node or block (as its origin) that holds the exact point o + t*d.
/// Requires a ray whose voxel indices over [t0, t1] fit in int32 (see validation.hpp); then
/// so do all block origins for t in [t0, t1].
class Membership {
 public:
  Membership(const ExactRay& ray, Grid grid);

  /// The lattice of axis a (0, 1, 2) along the ray.
  const AxisLattice& axis(int a) const { return axes_[a]; }

  /// The block index of axis a at t, for t in [t0, t1].
  std::int64_t index_at(int a, const mpq_class& t) const;

  /// c(num / den), den > 0, the fraction not necessarily reduced; t in [t0, t1].
  Index3 at(const mpz_class& num, const mpz_class& den) const;

  /// c(t) for t in [t0, t1].
  Index3 at(const mpq_class& t) const { return at(t.get_num(), t.get_den()); }

 private:
  std::array<AxisLattice, 3> axes_;
  std::int64_t block_edge_;
  mutable mpz_class index_;  // scratch, spares an allocation per call
};

}  // namespace celldda::oracle
