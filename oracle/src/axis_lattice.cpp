#include "axis_lattice.hpp"

namespace celldda::oracle {

AxisLattice::AxisLattice(const mpq_class& origin, const mpq_class& direction, Convention convention,
                         unsigned level)
    : origin_(origin),
      direction_(direction),
      offset_(convention == Convention::cell ? mpq_class(-1, 2) : mpq_class(0)),
      block_edge_(mpz_class(1) << level),
      direction_sign_(sgn(direction)) {
  const mpq_class origin_over_edge = (origin_ - offset_) / block_edge_;
  const mpq_class direction_over_edge = direction_ / block_edge_;
  origin_term_ = origin_over_edge.get_num() * direction_over_edge.get_den();
  direction_term_ = direction_over_edge.get_num() * origin_over_edge.get_den();
  denominator_term_ = origin_over_edge.get_den() * direction_over_edge.get_den();
  mpz_fdiv_q(constant_index_.get_mpz_t(), origin_over_edge.get_num_mpz_t(),
             origin_over_edge.get_den_mpz_t());
}

void AxisLattice::index_at(const mpz_class& num, const mpz_class& den, mpz_class& index) const {
  // x(t) does not move, so neither does its index.
  if (direction_sign_ == 0) {
    index = constant_index_;
    return;
  }
  mpz_mul(scratch_num_.get_mpz_t(), origin_term_.get_mpz_t(), den.get_mpz_t());
  mpz_addmul(scratch_num_.get_mpz_t(), direction_term_.get_mpz_t(), num.get_mpz_t());
  mpz_mul(scratch_den_.get_mpz_t(), denominator_term_.get_mpz_t(), den.get_mpz_t());
  mpz_fdiv_q(index.get_mpz_t(), scratch_num_.get_mpz_t(), scratch_den_.get_mpz_t());
}

mpq_class AxisLattice::boundary_time(std::int64_t k) const {
  const mpq_class boundary = offset_ + mpq_class(mpz_class(static_cast<long>(k)) * block_edge_);
  return (boundary - origin_) / direction_;
}

mpq_class AxisLattice::boundary_spacing() const { return mpq_class(block_edge_) / abs(direction_); }

}  // namespace celldda::oracle
