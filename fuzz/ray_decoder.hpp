// The byte decoder every fuzz target shares: any bytes become a ray and the choices around it,
// never failing (bytes past the end read as zero). Raw values let NaN, infinities, subnormals
// and -0.0 arrive; biased encodings make the hard values a single mutation away.
//
// Layout (integers little-endian, so a corpus file means the same ray on every machine):
//   byte 0   choices: bit 0 convention (0 cell, 1 node), bit 1 precision (0 double, 1 float),
//            bits 2-3 mode (0 exact, 1 seed, 2 fast, 3 exact)
//   byte 1   level: the grid's level is byte % 32; the requested level (fuzz_trace_robust) is
//            the byte itself when it is 224 or more (above max_level), else byte % 32
//   then 8 values ox oy oz dx dy dz t0 t1, each a tag byte and its payload (tag % 9):
//     0 raw      the T's bits: 4 bytes (float) or 8 (double)
//     1 integer  int8 k: k
//     2 half     int8 k: k + 1/2
//     3 beside   int8 k, int8 s: k / 2 moved |s % 9 - 4| ulps of T (nextafter), the sign of s % 9 -
//     4 4 huge     byte e, uint32 m: +-(1 + m 2^-32) 2^(20 + (e & 0x7f) % 12), minus when e & 0x80,
//                rounded once to T
//     5 tiny     uint16 e, byte m: +-(1 + m / 256) 2^-((e & 0x7fff) % (E + 1)), minus when
//                e & 0x8000; E = 149 (float) or 1074 (double): down to the smallest subnormal
//     6 zero     byte s: -0.0 when s & 1, else +0.0
//     7 dyadic   int8 k, byte j: k / 2^(j % 8)
//     8 decimal  int16 k: the T nearest to k / 10
// fuzz/make_seed_corpus.py writes this layout.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "celldda/ray.hpp"
#include "celldda/trace.hpp"

namespace celldda::fuzz {

/// What the first two bytes choose.
struct Choices {
  Grid grid;                     ///< level in 0..31
  unsigned requested_level = 0;  ///< may exceed max_level, to reach the level rejection
  bool float_precision = false;
  Mode mode = Mode::exact;
};

/// Reads bytes in order; past the end every byte is zero.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return position_ < size_ ? data_[position_++] : 0; }

  std::uint64_t unsigned_le(int bytes) {
    std::uint64_t value = 0;
    for (int i = 0; i < bytes; ++i) value |= std::uint64_t{byte()} << (8 * i);
    return value;
  }

  int signed8() { return static_cast<std::int8_t>(byte()); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

inline Choices read_choices(ByteReader& in) {
  const unsigned flags = in.byte(), level = in.byte();
  Choices choices;
  choices.grid.convention = flags & 1u ? Convention::node : Convention::cell;
  choices.float_precision = (flags & 2u) != 0;
  constexpr Mode modes[4] = {Mode::exact, Mode::seed, Mode::fast, Mode::exact};
  choices.mode = modes[flags >> 2 & 3u];
  choices.grid.level = level % (max_level + 1);
  choices.requested_level = level > 0xdf ? level : choices.grid.level;
  return choices;
}

template <class T>
T read_value(ByteReader& in) {
  using Bits = std::conditional_t<std::is_same_v<T, float>, std::uint32_t, std::uint64_t>;
  constexpr int min_exponent =
      std::numeric_limits<T>::digits - std::numeric_limits<T>::min_exponent;
  switch (in.byte() % 9) {
    case 0: {
      const Bits bits = static_cast<Bits>(in.unsigned_le(sizeof(T)));
      T value;
      std::memcpy(&value, &bits, sizeof value);
      return value;
    }
    case 1:
      return static_cast<T>(in.signed8());
    case 2:
      return static_cast<T>(in.signed8()) + T(0.5);
    case 3: {
      T value = static_cast<T>(in.signed8()) / 2;
      const int steps = static_cast<int>(in.byte() % 9) - 4;
      const T toward =
          steps < 0 ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
      for (int i = steps < 0 ? -steps : steps; i > 0; --i) value = std::nextafter(value, toward);
      return value;
    }
    case 4: {
      const unsigned e = in.byte();
      const double m =
          1 + std::ldexp(static_cast<double>(in.unsigned_le(4)), -32);  // exact: 33 bits
      return static_cast<T>((e & 0x80u ? -1 : 1) *
                            std::ldexp(m, 20 + static_cast<int>((e & 0x7fu) % 12)));
    }
    case 5: {
      const auto e = static_cast<unsigned>(in.unsigned_le(2));
      const T m = 1 + static_cast<T>(in.byte()) / 256;
      const T magnitude = std::ldexp(m, -static_cast<int>((e & 0x7fffu) % (min_exponent + 1)));
      return e & 0x8000u ? -magnitude : magnitude;
    }
    case 6:
      return in.byte() & 1u ? T(-0.0) : T(0.0);
    case 7: {
      const int k = in.signed8();
      return std::ldexp(static_cast<T>(k), -static_cast<int>(in.byte() % 8));
    }
    default:
      return static_cast<T>(static_cast<std::int16_t>(in.unsigned_le(2))) / T(10);
  }
}

template <class T>
Ray<T> read_ray(ByteReader& in) {
  Ray<T> ray;
  for (T& o : ray.origin) o = read_value<T>(in);
  for (T& d : ray.direction) d = read_value<T>(in);
  ray.t0 = read_value<T>(in);
  ray.t1 = read_value<T>(in);
  return ray;
}

/// Decodes `data` and calls `visit(const Ray<T>&, const Choices&)` with T the chosen precision.
template <class Visitor>
void decode(const std::uint8_t* data, std::size_t size, Visitor&& visit) {
  ByteReader in(data, size);
  const Choices choices = read_choices(in);
  if (choices.float_precision)
    visit(read_ray<float>(in), choices);
  else
    visit(read_ray<double>(in), choices);
}

}  // namespace celldda::fuzz
