// IEEE-754 facts the exact mode stands on, checked at compile time, and the few bit-level
// operations on them: neighbours, gaps between neighbours, decomposition into integers.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#if defined(__FAST_MATH__)
#error "celldda's exact mode needs IEEE arithmetic: do not compile it with -ffast-math"
#endif

// CELLDDA_COLD marks the exact fallbacks: out of line and out of the hot path's way.
// CELLDDA_HOT_INLINE marks the per-step fast paths, which compilers otherwise may call. The
// coverage build defines it as plain `inline` (CMakePresets.json): gcov counts every inlined
// copy of a line apart, so a branch that one copy takes and another never does would read as
// not covered; one out-of-line copy counts each branch of the source once.
#if defined(__GNUC__) || defined(__clang__)
#define CELLDDA_COLD __attribute__((noinline, cold))
#ifndef CELLDDA_HOT_INLINE
#define CELLDDA_HOT_INLINE inline __attribute__((always_inline))
#endif
#else
#define CELLDDA_COLD
#ifndef CELLDDA_HOT_INLINE
#define CELLDDA_HOT_INLINE inline
#endif
#endif

namespace celldda::exact {

static_assert(std::numeric_limits<double>::is_iec559 && std::numeric_limits<float>::is_iec559,
              "IEEE-754 binary32 and binary64 are required");
// Every error bound below assumes each operation rounds once to its own type (no x87
// extended precision).
static_assert(FLT_EVAL_METHOD == 0, "float and double expressions must evaluate in their own type");

/// The unsigned integer as wide as T.
template <class T>
using bits_of = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

template <class T>
bits_of<T> to_bits(T x) {
  bits_of<T> b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

template <class T>
T from_bits(bits_of<T> b) {
  T x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

/// `condition ? x : y`, chosen on the bits: compilers keep a conditional expression on
/// floating-point values as a branch, which on a data-dependent condition mispredicts.
template <class T>
CELLDDA_HOT_INLINE T select(bool condition, T x, T y) {
  const bits_of<T> mask = bits_of<T>{0} - static_cast<bits_of<T>>(condition);
  return from_bits<T>((to_bits(x) & mask) | (to_bits(y) & ~mask));
}

/// The next representable T above x (x finite and below the largest finite value).
template <class T>
T next_up(T x) {
  if (x == 0) return std::numeric_limits<T>::denorm_min();  // from either zero
  const bits_of<T> b = to_bits(x);
  return from_bits<T>(x > 0 ? b + 1 : b - 1);
}

/// The next representable T below x (x finite and above the lowest finite value).
template <class T>
T next_down(T x) {
  return -next_up(-x);
}

/// Whether the finite x has an even last significand bit (the tie-breaking rule).
template <class T>
bool has_even_significand(T x) {
  return (to_bits(x) & 1u) == 0;
}

/// A finite nonzero double as the exact integer product significand * 2^exponent,
/// significand < 2^53, exponent in [-1074, 971].
struct Decomposed {
  std::uint64_t significand;
  int exponent;
  bool negative;
};

inline Decomposed decompose(double x) {
  const std::uint64_t b = to_bits(x);
  const int biased = static_cast<int>((b >> 52) & 0x7ff);
  const std::uint64_t fraction = b & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0) return {fraction, -1074, (b >> 63) != 0};  // subnormal or zero
  return {fraction | (std::uint64_t{1} << 52), biased - 1075, (b >> 63) != 0};
}

}  // namespace celldda::exact
