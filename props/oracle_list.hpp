// The oracle's answer in the library's terms, and the comparison every exact property makes:
// identical errors, truncation and index lists, and every time equal to the oracle's exact
// time correctly rounded in the ray's precision (contract section 4).
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda_oracle/oracle.hpp"
#include "celldda_oracle/rounding.hpp"
#include "support/trace_list.hpp"

namespace celldda::props {

/// The cap on entries in every comparison: both sides cut at it, and must cut alike.
inline constexpr std::size_t entry_cap = 4096;

/// An exact value correctly rounded to T, once (never float through double).
template <class T>
T round_to(const CGAL::Exact_rational& value) {
  if constexpr (std::is_same_v<T, float>)
    return oracle::round_to_float(value);
  else
    return oracle::round_to_double(value);
}

/// An answer as a list of entries with times in T: the library's, or the oracle's rounded.
template <class T>
struct List {
  RayError error = RayError::none;
  bool truncated = false;
  std::vector<Entry<T>> entries;
};

/// The library's answer in `mode`, cut at `cap`.
template <class T>
List<T> library_list(const Ray<T>& ray, Grid grid, Mode mode, std::size_t cap = entry_cap);

/// The oracle's answer, each exact time rounded once to T (round_to_float for float rays:
/// never through double), cut at entry_cap.
template <class T>
List<T> oracle_list(const Ray<T>& ray, Grid grid);

/// "" when the two answers are identical (times compared bit for bit, except that -0 == +0);
/// else the first difference, with both entries in the trace format.
template <class T>
std::string first_difference(const List<T>& got, const List<T>& expected);

}  // namespace celldda::props
