// Every mode's times stay inside [t0, t1], never decrease, and chain (each exit is the next
// entry's enter), on rays whose ends lie within a few ulps of a crossing: there fast mode's
// approximate times fall outside the range unless clamped (fast_dda.hpp), and exact mode's
// correctly rounded ones land on t0 or t1. The seed mode makes no such promise.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "generators.hpp"
#include "oracle_list.hpp"
#include "require.hpp"
#include "support/range_check.hpp"

namespace celldda::props {
namespace {

template <class T>
void times_stay_in_range(Mode mode) {
  const Grid grid = *props::grid();
  const Ray<T> ray = *near_end_crossing_ray<T>(grid);
  const List<T> list = library_list(ray, grid, mode);
  RC_PRE(list.error == RayError::none && !list.truncated);
  RC_CLASSIFY(testing::crossing_on_an_end(ray, list.entries), "a crossing on t0 or t1");
  require_no_problem(grid, testing::range_problem(ray, list.entries));
}

RC_GTEST_PROP(RangeEnds, FastDouble, ()) { times_stay_in_range<double>(Mode::fast); }
RC_GTEST_PROP(RangeEnds, FastFloat, ()) { times_stay_in_range<float>(Mode::fast); }
RC_GTEST_PROP(RangeEnds, ExactDouble, ()) { times_stay_in_range<double>(Mode::exact); }
RC_GTEST_PROP(RangeEnds, ExactFloat, ()) { times_stay_in_range<float>(Mode::exact); }

}  // namespace
}  // namespace celldda::props
