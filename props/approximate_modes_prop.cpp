// The seed and fast modes against the oracle. Their differences are what they trade (their
// headers say what), so they are classified and counted (RC_TAG: missing cell, spurious cell,
// order, zero-length difference, time error in ulps), not failed. What fast mode promises
// never to trade is a property: the exact start and end cells and one-block steps.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "difference.hpp"
#include "exact_checks.hpp"
#include "generators.hpp"
#include "grids.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

template <class T>
void count_differences(Mode mode) {
  const Ray<T> ray = *any_ray<T>();
  const Grid grid = *rc::gen::elementOf(reference_grids);
  const List<T> got = library_list(ray, grid, mode);
  const List<T> expected = oracle_list(ray, grid);
  // Validation is shared by every mode.
  RC_ASSERT(got.error == expected.error);
  for (const std::string& tag : classify_difference(got, expected)) RC_TAG(tag);
}

template <class T>
std::string fast_promise_problem(const Ray<T>& ray, Grid grid, const List<T>& got,
                                 const List<T>& expected) {
  if (got.error != expected.error) return "the modes reject differently";
  if (got.entries.empty() || got.entries.front().ijk != expected.entries.front().ijk)
    return "a wrong start cell";
  if (!got.truncated && !expected.truncated &&
      got.entries.back().ijk != expected.entries.back().ijk)
    return "a wrong end cell";
  for (std::size_t i = 0; i + 1 < got.entries.size(); ++i)
    if (!transition(ray, grid, got.entries[i].ijk, got.entries[i + 1].ijk))
      return "entry " + std::to_string(i) + " is not followed by a one-block step";
  return "";
}

template <class T>
void fast_mode_keeps_its_promises() {
  const Ray<T> ray = *any_ray<T>();
  const Grid grid = *props::grid();
  const List<T> expected = oracle_list(ray, grid);
  RC_PRE(expected.error == RayError::none);
  require_no_problem(
      grid, fast_promise_problem(ray, grid, library_list(ray, grid, Mode::fast), expected));
}

RC_GTEST_PROP(ApproximateModes, SeedDouble, ()) { count_differences<double>(Mode::seed); }
RC_GTEST_PROP(ApproximateModes, SeedFloat, ()) { count_differences<float>(Mode::seed); }
RC_GTEST_PROP(ApproximateModes, FastDouble, ()) { count_differences<double>(Mode::fast); }
RC_GTEST_PROP(ApproximateModes, FastFloat, ()) { count_differences<float>(Mode::fast); }
RC_GTEST_PROP(FastMode, KeepsEndCellsAndStepsDouble, ()) { fast_mode_keeps_its_promises<double>(); }
RC_GTEST_PROP(FastMode, KeepsEndCellsAndStepsFloat, ()) { fast_mode_keeps_its_promises<float>(); }

}  // namespace
}  // namespace celldda::props
