// The exact fallback: a fixed-point accumulator wide enough to hold any short sum of doubles
// and products of two doubles without rounding (Kulisch's long accumulator).
//
// Invariant: the value is the two's-complement integer held in `limbs_` times 2^lsb_exponent.
// A double is significand * 2^e with significand < 2^53 and e >= -1074; a product of two is
// < 2^106 * 2^e with e >= -2148, and below 2^2048 in magnitude. With an extra scale of
// 2^scale (|scale| <= 2, used for midpoints) the lowest bit needed is 2^-2150, and a sum of
// fewer than 2^20 such terms stays below 2^2071: 4224 bits from 2^-2150 cover both with the
// sign bit to spare. No term is ever rounded, so sign() is the exact sign of the sum.
//
// It costs about a hundred nanoseconds; the traversal calls it only when a floating-point
// filter cannot decide.
#pragma once

#include <array>
#include <cstdint>

#include "celldda/exact/ieee.hpp"

namespace celldda::exact {

__extension__ typedef unsigned __int128 uint128;  // GCC and Clang; pedantic-clean

/// Sums doubles and products of two doubles without rounding; sign() is exact.
class ExactAccumulator {
 public:
  /// Adds x * 2^scale, |scale| <= 2.
  void add(double x, int scale = 0) {
    if (x == 0) return;
    const Decomposed d = decompose(x);
    add_scaled(d.significand, d.exponent + scale, d.negative);
  }

  /// Adds a * b * 2^scale, |scale| <= 2.
  void add_product(double a, double b, int scale = 0) {
    if (a == 0 || b == 0) return;
    const Decomposed x = decompose(a);
    const Decomposed y = decompose(b);
    add_scaled(static_cast<uint128>(x.significand) * y.significand,
               x.exponent + y.exponent + scale, x.negative != y.negative);
  }

  /// The exact sign of the sum: -1, 0 or +1.
  int sign() const {
    if (limbs_.back() >> 63) return -1;
    for (std::uint64_t limb : limbs_)
      if (limb != 0) return 1;
    return 0;
  }

 private:
  static constexpr int lsb_exponent = -2150;
  static constexpr int limb_count = 66;  // 4224 bits

  // Adds or subtracts magnitude * 2^exponent, magnitude < 2^106.
  void add_scaled(uint128 magnitude, int exponent, bool negative) {
    const int position = exponent - lsb_exponent;
    const int first = position / 64;
    const int shift = position % 64;
    const auto low = static_cast<std::uint64_t>(magnitude);
    const auto high = static_cast<std::uint64_t>(magnitude >> 64);  // < 2^42
    // magnitude << shift spans at most three limbs (106 + 63 bits).
    const std::uint64_t words[3] = {
        low << shift,
        shift == 0 ? high : (low >> (64 - shift)) | (high << shift),
        shift == 0 ? 0 : high >> (64 - shift),
    };
    if (negative)
      subtract_words(words, first);
    else
      add_words(words, first);
  }

  void add_words(const std::uint64_t (&words)[3], int first) {
    std::uint64_t carry = 0;
    for (int i = first; i < limb_count; ++i) {
      const std::uint64_t word = i - first < 3 ? words[i - first] : 0;
      if (word == 0 && carry == 0 && i - first >= 3) break;
      const uint128 sum = static_cast<uint128>(limbs_[i]) + word + carry;
      limbs_[i] = static_cast<std::uint64_t>(sum);
      carry = static_cast<std::uint64_t>(sum >> 64);
    }
  }

  void subtract_words(const std::uint64_t (&words)[3], int first) {
    std::uint64_t borrow = 0;
    for (int i = first; i < limb_count; ++i) {
      const std::uint64_t word = i - first < 3 ? words[i - first] : 0;
      if (word == 0 && borrow == 0 && i - first >= 3) break;
      const std::uint64_t limb = limbs_[i];
      const std::uint64_t difference = limb - word - borrow;
      borrow = (limb < word || (limb == word && borrow)) ? 1 : 0;
      limbs_[i] = difference;
    }
  }

  std::array<std::uint64_t, limb_count> limbs_{};
};

}  // namespace celldda::exact
