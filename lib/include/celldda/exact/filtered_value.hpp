// The fast filter of the sphere predicates (points/sphere_hit.hpp): a double-double value
// with a running error bound. A FilteredValue holds hi, lo and err with the invariant
//
//     |x - (hi + lo)| <= err,
//
// x being the value the same expression has in exact real arithmetic, hi + lo the exact sum
// of two doubles. sign() answers only when that invariant proves the sign, else `undecided`
// (then the caller evaluates the expression again on exact::Expansion).
//
// Where the bounds hold. Each rounded operation is bounded by |fl(s) - s| <= u |fl(s)|,
// u = 2^-53 (round to nearest; for s in the normal range or exact), and two_sum and
// two_product are taken as exact. Both are true when every input is an integer multiple of a
// power of two, and every product the expression forms has operands whose quanta q_a, q_b
// satisfy q_a q_b >= 2^-1074, with all values far below 2^1023: then every value, rounded or
// not, is a multiple of its quantum (rounding happens only where the ulp is at least the
// quantum), a product below 2^53 q_a q_b is exact and one above it is normal. The sphere
// predicates' input domain guarantees this (sphere_hit.hpp).
//
// The error terms are themselves computed in double. Each formula below is at most 16 rounded
// operations on nonnegative numbers: each keeps at least (1 - u) of its exact result in the
// normal range, and below it only a product can lose, at most 2^-1075, then only added. So the
// computed formula E' >= (1 - u)^16 E - 16 * 2^-1075, and widen(E') = fl(fl(E' (1 + 2^-48)) +
// 2^-1060) >= (1 - u)^18 (1 + 32 u) E + (2^-1060 (1 - u) - 18 * 2^-1075) >= E, since
// (1 - 18 u)(1 + 32 u) >= 1. widen's absolute 2^-1060 is far below any nonzero value the
// predicates test (their quanta are >= 2^-1032), so it costs the filter nothing.
#pragma once

#include <cmath>

#include "celldda/exact/bounded_double.hpp"
#include "celldda/exact/error_free.hpp"

namespace celldda::exact {

/// hi + lo, within err of the exact value of the expression that produced it.
class FilteredValue {
 public:
  /// What sign() returns when the bound cannot prove the sign.
  static constexpr int undecided = 2;

  FilteredValue() = default;
  /// The double x, exactly.
  explicit FilteredValue(double x) : hi_(x) {}
  /// hi + lo, exactly.
  FilteredValue(double hi, double lo) {
    const TwoTerm s = two_sum(hi, lo);
    hi_ = s.hi;
    lo_ = s.lo;
  }

  friend CELLDDA_HOT_INLINE FilteredValue operator+(const FilteredValue& a, const FilteredValue& b) {
    const TwoTerm s = two_sum(a.hi_, b.hi_);
    const double lows = a.lo_ + b.lo_;  // rounded: u |lows|
    const double low = lows + s.lo;     // rounded: u |low|
    const TwoTerm r = two_sum(s.hi, low);
    return {r, widen(a.err_ + b.err_ + unit * (std::fabs(lows) + std::fabs(low)))};
  }

  friend CELLDDA_HOT_INLINE FilteredValue operator-(const FilteredValue& a) { return {{-a.hi_, -a.lo_}, a.err_}; }

  friend CELLDDA_HOT_INLINE FilteredValue operator-(const FilteredValue& a, const FilteredValue& b) {
    return a + (-b);
  }

  // (a + da)(b + db) = ab + a db + b da + da db with |da| <= a.err, |db| <= b.err; ab is
  // hi_a hi_b (exact, two_product) + the cross terms, whose five roundings are bounded each.
  friend CELLDDA_HOT_INLINE FilteredValue operator*(const FilteredValue& a, const FilteredValue& b) {
    const TwoTerm p = two_product(a.hi_, b.hi_);
    const double x = a.hi_ * b.lo_, y = a.lo_ * b.hi_, z = a.lo_ * b.lo_;
    const double xy = x + y;
    const double cross = xy + z;
    const double low = cross + p.lo;
    const TwoTerm r = two_sum(p.hi, low);
    const double size_a = std::fabs(a.hi_) + std::fabs(a.lo_);
    const double size_b = std::fabs(b.hi_) + std::fabs(b.lo_);
    const double rounding = std::fabs(x) + std::fabs(y) + std::fabs(z) + std::fabs(xy) +
                            std::fabs(cross) + std::fabs(low);
    return {r, widen(size_a * b.err_ + size_b * a.err_ + a.err_ * b.err_ + unit * rounding)};
  }

  /// The sign of the exact value (-1, 0, +1) when the bound proves it, else `undecided`.
  /// hi + lo is canonical (|lo| <= u |hi|), so |hi + lo| >= (1 - u) |hi| > err once
  /// |hi| > 2 err; with err == 0 the value is exactly hi + lo, whose sign is hi's.
  int sign() const {
    if (err_ == 0 || std::fabs(hi_) > 2 * err_) return (hi_ > 0) - (hi_ < 0);
    return undecided;
  }

  /// hi + lo rounded: an estimate of the exact value.
  double estimate() const { return hi_; }

  /// The value rounded to one double, v = fl(hi + lo), for the cheaper filter: |x - v| <=
  /// err + |v - (hi + lo)| <= err + u |v|, and widen() makes the bound computed in double (two
  /// roundings) at least that, as in the header.
  BoundedDouble bounded() const {
    const double v = hi_ + lo_;
    return BoundedDouble::within(v, widen(err_ + unit * std::fabs(v)));
  }

 private:
  static constexpr double unit = 0x1p-53;

  FilteredValue(TwoTerm value, double err) : hi_(value.hi), lo_(value.lo), err_(err) {}

  static double widen(double bound) { return bound * (1 + 0x1p-48) + 0x1p-1060; }

  double hi_ = 0;
  double lo_ = 0;
  double err_ = 0;
};

}  // namespace celldda::exact
