// Translating the origin by an integer vector k 2^L (a whole number of blocks) shifts every
// index by it and changes no time: crossing times depend on boundary - origin only. Holds
// where the translated origin is exact in T; other cases are discarded.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "exactness.hpp"
#include "generators.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

template <class T>
void translation_shifts_indices() {
  const Ray<T> ray = *any_ray<T>();
  const Grid grid{*rc::gen::element(Convention::cell, Convention::node),
                  *rc::gen::element(0u, 3u, 7u, 20u)};
  Ray<T> moved = ray;
  Index3 shift{};
  for (int a = 0; a < 3; ++a) {
    shift[a] = static_cast<std::int32_t>(*small_integer(3) * (std::int64_t{1} << grid.level));
    const T offset = static_cast<T>(shift[a]);  // at most 3 * 2^20: exact in float
    RC_PRE(adds_exactly(ray.origin[a], offset));
    moved.origin[a] = ray.origin[a] + offset;
  }
  List<T> expected = library_list(ray, grid, Mode::exact);
  for (Entry<T>& e : expected.entries)
    for (int a = 0; a < 3; ++a) e.ijk[a] += shift[a];
  require_no_problem(grid, first_difference(library_list(moved, grid, Mode::exact), expected));
}

RC_GTEST_PROP(Translation, Double, ()) { translation_shifts_indices<double>(); }
RC_GTEST_PROP(Translation, Float, ()) { translation_shifts_indices<float>(); }

}  // namespace
}  // namespace celldda::props
