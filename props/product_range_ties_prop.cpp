// Exact mode decides near-ties right where the cross products of its tie comparison
// underflow or overflow in double (product_extreme_ray): the rounded crossing times are equal,
// the exact ones differ by a relative 2^-54, and two_product alone would call them a tie.
// Float rays need no such guard (their double products lie in [2^-298, 2^257)); the case
// file oracle/cases/tie_guard.txt holds float near-ties at float's small values.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "generators.hpp"
#include "grids.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

RC_GTEST_PROP(ProductRangeTies, ExactModeMatchesOracle, ()) {
  const Ray<double> ray = *product_extreme_ray();
  for (Grid grid : reference_grids) {
    const List<double> got = library_list(ray, grid, Mode::exact);
    RC_ASSERT(got.error == RayError::none);  // every such ray is valid: it must test the guard
    require_no_problem(grid, first_difference(got, oracle_list(ray, grid)));
  }
}

}  // namespace
}  // namespace celldda::props
