// Exact mode equals the oracle: the same index list, zero-length entries included, and every
// time the oracle's exact time correctly rounded in the ray's precision (contract section 4),
// for float and double rays in both conventions at levels 0, 3 and 7.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "generators.hpp"
#include "grids.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

template <class T>
bool has_zero_length_entry(const List<T>& list) {
  for (const Entry<T>& e : list.entries)
    if (e.t_enter == e.t_exit && list.entries.size() > 1) return true;
  return false;
}

template <class T>
void exact_mode_matches_oracle() {
  const Ray<T> ray = *any_ray<T>();
  bool zero_length = false, truncated = false;
  for (Grid grid : reference_grids) {
    const List<T> expected = oracle_list(ray, grid);
    require_no_problem(grid, first_difference(library_list(ray, grid, Mode::exact), expected));
    zero_length = zero_length || has_zero_length_entry(expected);
    truncated = truncated || expected.truncated;
  }
  RC_CLASSIFY(zero_length, "with a zero-length entry");
  RC_CLASSIFY(truncated, "cut at the cap");
}

RC_GTEST_PROP(ExactVsOracle, Double, ()) { exact_mode_matches_oracle<double>(); }
RC_GTEST_PROP(ExactVsOracle, Float, ()) { exact_mode_matches_oracle<float>(); }

}  // namespace
}  // namespace celldda::props
