// The `trace` text format of contract section 5: reading ray lines and printing answers.
// Shared by `celldda trace` and `celldda-oracle trace` so that their outputs diff as text.
#pragma once

#include <array>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "celldda/ray.hpp"

namespace celldda::text {

/// The precision a ray line is read in and traced at.
enum class Precision : std::uint8_t { float32, float64 };

/// What one input line turned out to be.
enum class LineKind : std::uint8_t {
  skip,        ///< blank or a `#` comment: not a ray, not numbered
  ray,         ///< eight numbers: ox oy oz dx dy dz t0 t1
  unreadable,  ///< anything else: numbered, answered with `error n unreadable line`
};

/// The reason printed for an unreadable line.
inline constexpr const char* unreadable_reason = "unreadable line";

/// Reads one NUL-terminated line. On LineKind::ray, `values` holds the eight numbers, each
/// read by strtod, or by strtof for float32 (then widened, which is exact).
inline LineKind parse_line(const char* line, Precision precision, std::array<double, 8>& values) {
  const char* p = line;
  while (std::isspace(static_cast<unsigned char>(*p))) ++p;
  if (*p == '\0' || *p == '#') return LineKind::skip;
  for (double& value : values) {
    char* end = nullptr;
    // strtod/strtof set ERANGE on overflow and underflow; the contract takes the value they
    // return (inf, or the nearest subnormal), so errno is not an error here.
    value = precision == Precision::float32 ? static_cast<double>(std::strtof(p, &end))
                                            : std::strtod(p, &end);
    if (end == p) return LineKind::unreadable;
    if (*end != '\0' && !std::isspace(static_cast<unsigned char>(*end))) return LineKind::unreadable;
    p = end;
    while (std::isspace(static_cast<unsigned char>(*p))) ++p;
  }
  return *p == '\0' ? LineKind::ray : LineKind::unreadable;
}

/// The ray held by eight parsed values, in precision T (exact: the values were read in T).
template <class T>
Ray<T> to_ray(const std::array<double, 8>& v) {
  Ray<T> ray;
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = static_cast<T>(v[a]);
    ray.direction[a] = static_cast<T>(v[3 + a]);
  }
  ray.t0 = static_cast<T>(v[6]);
  ray.t1 = static_cast<T>(v[7]);
  return ray;
}

/// `ray n m` or `ray n m truncated`.
inline void print_header(std::FILE* out, std::uint64_t n, std::uint64_t m, bool truncated) {
  std::fprintf(out, truncated ? "ray %llu %llu truncated\n" : "ray %llu %llu\n",
               static_cast<unsigned long long>(n), static_cast<unsigned long long>(m));
}

/// `i j k t_enter t_exit`, times in C's %a. A time is the rounded value of an exact
/// rational, and zero has no sign there, so -0 is printed as +0.
inline void print_entry(std::FILE* out, const Index3& ijk, double t_enter, double t_exit) {
  std::fprintf(out, "%d %d %d %a %a\n", ijk[0], ijk[1], ijk[2], t_enter + 0.0, t_exit + 0.0);
}

/// `error n <reason>`.
inline void print_error(std::FILE* out, std::uint64_t n, const char* reason) {
  std::fprintf(out, "error %llu %s\n", static_cast<unsigned long long>(n), reason);
}

}  // namespace celldda::text
