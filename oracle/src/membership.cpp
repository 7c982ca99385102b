#include "membership.hpp"

namespace celldda::oracle {

Membership::Membership(const ExactRay& ray, Grid grid)
    : axes_{AxisLattice(ray.origin[0], ray.direction[0], grid.convention, grid.level),
            AxisLattice(ray.origin[1], ray.direction[1], grid.convention, grid.level),
            AxisLattice(ray.origin[2], ray.direction[2], grid.convention, grid.level)},
      block_edge_(std::int64_t{1} << grid.level) {}

std::int64_t Membership::index_at(int a, const mpq_class& t) const {
  axes_[a].index_at(t, index_);
  return mpz_get_si(index_.get_mpz_t());
}

Index3 Membership::at(const mpz_class& num, const mpz_class& den) const {
  Index3 origin;
  for (int a = 0; a < 3; ++a) {
    axes_[a].index_at(num, den, index_);
    origin[a] = static_cast<std::int32_t>(mpz_get_si(index_.get_mpz_t()) * block_edge_);
  }
  return origin;
}

}  // namespace celldda::oracle
