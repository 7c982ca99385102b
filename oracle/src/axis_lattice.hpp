// One axis of the lattice seen along a ray: which block holds the exact coordinate
// x(t) = o + t*d, and when x(t) meets a block boundary. Internal to the oracle.
#pragma once

#include <cstdint>

#include <gmpxx.h>

#include "celldda/ray.hpp"

namespace celldda::oracle {

/// Along one axis, with s = 0 (node) or -1/2 (cell) and D = 2^level, block k spans
/// [s + k*D, s + (k+1)*D) and holds x when k = floor((x - s) / D) (contract section 1).
class AxisLattice {
 public:
  AxisLattice(const mpq_class& origin, const mpq_class& direction, Convention convention,
              unsigned level);

  /// -1, 0 or +1: the direction in which x(t) moves.
  int direction_sign() const { return direction_sign_; }

  /// Sets `index` to floor((x(t) - s) / D) for t = num / den, den > 0 (the fraction need not
  /// be reduced, so callers can pass midpoints without a gcd).
  void index_at(const mpz_class& num, const mpz_class& den, mpz_class& index) const;

  /// The same for a rational t.
  void index_at(const mpq_class& t, mpz_class& index) const {
    index_at(t.get_num(), t.get_den(), index);
  }

  /// The t at which x(t) is on boundary s + k*D, the lower bound of block k. Requires a
  /// nonzero direction.
  mpq_class boundary_time(std::int64_t k) const;

  /// The t between two consecutive boundaries, D / |d|. Requires a nonzero direction.
  mpq_class boundary_spacing() const;

 private:
  mpq_class origin_;
  mpq_class direction_;
  mpq_class offset_;      // s
  mpz_class block_edge_;  // D
  int direction_sign_;
  // (x(t) - s) / D = (A/B) + t*(C/E) with A/B = (o - s)/D and C/E = d/D in lowest terms; at
  // t = p/q that is (A*E*q + C*B*p) / (B*E*q). These are A*E, C*B and B*E.
  mpz_class origin_term_;
  mpz_class direction_term_;
  mpz_class denominator_term_;
  mpz_class constant_index_;  // the index at every t when the direction is zero
  // Scratch for index_at, kept to spare the inner loop an allocation per call.
  mutable mpz_class scratch_num_;
  mutable mpz_class scratch_den_;
};

}  // namespace celldda::oracle
