// Exact arithmetic on Shewchuk expansions (Shewchuk 1997): a value held as an unevaluated sum
// of doubles, nonoverlapping and in increasing magnitude, with zero components removed. Sums
// and products of expansions are exact; the sign of an expansion is the sign of its largest
// (last) component. The exact fallback of filtered predicates whose terms are products of more
// than two doubles (points/sphere_hit.hpp).
//
// Exactness: two_sum is exact unless a sum overflows; two_product(a, b) is exact when the
// product's lowest bit is at least 2^-1074 (error_free.hpp). Callers keep every component an
// integer multiple of a power of two q >= 2^-1074 and every value far below 2^1023: then
// every product's error is representable and nothing overflows.
//
// The components live in a std::vector: an expansion's length depends on how spread out its
// value's bits are, and the fallback that uses it is rare.
#pragma once

#include <cstddef>
#include <vector>

#include "celldda/exact/error_free.hpp"

namespace celldda::exact {

/// Shewchuk's Grow-Expansion with zero elimination: adds b exactly to the nonoverlapping,
/// increasing, zero-free components[0, size), keeping those properties (his Theorem 10), and
/// returns the new size, at most size + 1 (components must hold that many). Written in place:
/// the output index never passes the input index.
inline std::size_t grow_expansion(double* components, std::size_t size, double b) {
  if (b == 0) return size;
  double carry = b;
  std::size_t out = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const TwoTerm sum = two_sum(carry, components[i]);
    if (sum.lo != 0) components[out++] = sum.lo;
    carry = sum.hi;
  }
  if (carry != 0) components[out++] = carry;
  return out;
}

/// An exact real number as a sum of nonoverlapping doubles (increasing magnitude, no zeros).
class Expansion {
 public:
  Expansion() = default;
  explicit Expansion(double x) {
    if (x != 0) components_.push_back(x);
  }
  /// hi + lo exactly.
  Expansion(double hi, double lo) : Expansion(lo) { grow(hi); }

  friend Expansion operator+(Expansion a, const Expansion& b) {
    for (double x : b.components_) a.grow(x);
    return a;
  }
  friend Expansion operator-(Expansion a) {
    for (double& x : a.components_) x = -x;  // negation keeps every property
    return a;
  }
  friend Expansion operator-(Expansion a, const Expansion& b) {
    for (double x : b.components_) a.grow(-x);
    return a;
  }
  friend Expansion operator*(const Expansion& a, const Expansion& b) {
    Expansion product;
    for (double x : a.components_)
      for (double y : b.components_) {
        const TwoTerm p = two_product(x, y);
        product.grow(p.lo);
        product.grow(p.hi);
      }
    return product;
  }

  /// The exact sign: -1, 0 or +1.
  int sign() const {
    if (components_.empty()) return 0;
    return components_.back() > 0 ? 1 : -1;
  }

 private:
  void grow(double b) {
    if (b == 0) return;
    const std::size_t size = components_.size();
    components_.push_back(0);
    components_.resize(grow_expansion(components_.data(), size, b));
  }

  std::vector<double> components_;
};

}  // namespace celldda::exact
