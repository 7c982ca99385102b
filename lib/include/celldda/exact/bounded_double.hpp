// The first and cheapest filter of the sphere predicates (points/sphere_hit.hpp): a plain double
// with a running error bound, tried before the double-double FilteredValue
// (filtered_value.hpp). A BoundedDouble holds v and err with the invariant
//
//     |x - v| <= err,
//
// x being the value the same expression has in exact real arithmetic. It decides the signs
// that are far from zero (f and g at t0 and t1, D of a clear miss or hit) in a sixth of
// FilteredValue's operations; near zero it answers `undecided` and the double-double filter
// runs next.
//
// Where the bounds hold: as in filtered_value.hpp, every rounded operation obeys
// |fl(s) - s| <= u |fl(s)|, u = 2^-53, in the sphere predicates' input domain (each value is a
// multiple of its quantum, so a result below the normal range is exact). Then
//   fl(a + b):  |x_a + x_b - fl(v_a + v_b)| <= err_a + err_b + u |fl(v_a + v_b)|;
//   fl(a b):    |x_a x_b - v_a v_b| <= |v_a| err_b + |v_b| err_a + err_a err_b,
//               plus u |fl(v_a v_b)|.
// The error terms are computed in double, each formula at most 7 rounded operations on
// nonnegative numbers; filtered_value.hpp's widen() argument (which allows 16) makes the
// computed bound at least the exact one.
#pragma once

#include <cmath>

namespace celldda::exact {

/// v, within err of the exact value of the expression that produced it.
class BoundedDouble {
 public:
  /// What sign() returns when the bound cannot prove the sign.
  static constexpr int undecided = 2;

  BoundedDouble() = default;
  /// The double x, exactly.
  explicit BoundedDouble(double x) : value_(x) {}
  /// hi + lo, rounded once (exactly hi when lo is 0).
  BoundedDouble(double hi, double lo) : value_(hi + lo) {
    if (lo != 0) err_ = widen(unit * std::fabs(value_));
  }

  friend BoundedDouble operator+(const BoundedDouble& a, const BoundedDouble& b) {
    const double s = a.value_ + b.value_;
    return bounded(s, widen(a.err_ + b.err_ + unit * std::fabs(s)));
  }

  friend BoundedDouble operator-(const BoundedDouble& a) { return bounded(-a.value_, a.err_); }

  friend BoundedDouble operator-(const BoundedDouble& a, const BoundedDouble& b) {
    return a + (-b);
  }

  friend BoundedDouble operator*(const BoundedDouble& a, const BoundedDouble& b) {
    const double p = a.value_ * b.value_;
    return bounded(p, widen(std::fabs(a.value_) * b.err_ + std::fabs(b.value_) * a.err_ +
                            a.err_ * b.err_ + unit * std::fabs(p)));
  }

  /// v within err of the exact value, as the caller has proved (FilteredValue::bounded()).
  static BoundedDouble within(double value, double err) { return bounded(value, err); }

  /// The sign of the exact value (-1, 0, +1) when the bound proves it, else `undecided`:
  /// |x - v| <= err < |v| gives x the sign of v; with err == 0, x is v.
  int sign() const {
    if (err_ == 0 || std::fabs(value_) > err_) return (value_ > 0) - (value_ < 0);
    return undecided;
  }

  /// v: an estimate of the exact value.
  double estimate() const { return value_; }

 private:
  static constexpr double unit = 0x1p-53;

  static BoundedDouble bounded(double value, double err) {
    BoundedDouble b(value);
    b.err_ = err;
    return b;
  }

  // filtered_value.hpp's widen(): the bound computed in double made at least the exact one.
  static double widen(double bound) { return bound * (1 + 0x1p-48) + 0x1p-1060; }

  double value_ = 0;
  double err_ = 0;
};

}  // namespace celldda::exact
