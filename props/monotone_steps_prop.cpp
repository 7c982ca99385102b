// Each index moves monotonically in the sign of its direction component, by exactly one
// block per step, and an axis with d = 0 never moves (exact mode, any convention and level).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "exact_checks.hpp"
#include "generators.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

template <class T>
std::string step_problem(const Ray<T>& ray, Grid grid, const List<T>& list) {
  for (std::size_t i = 0; i + 1 < list.entries.size(); ++i)
    if (!transition(ray, grid, list.entries[i].ijk, list.entries[i + 1].ijk))
      return "entry " + std::to_string(i) + " to " + std::to_string(i + 1) +
             " is not one block forward on each moving axis:\n" +
             testing::to_text(std::vector<Entry<T>>{list.entries[i], list.entries[i + 1]});
  return "";
}

template <class T>
void indices_step_monotonically() {
  const Ray<T> ray = *any_ray<T>();
  const Grid grid = *props::grid();
  require_no_problem(grid, step_problem(ray, grid, library_list(ray, grid, Mode::exact)));
}

RC_GTEST_PROP(MonotoneSteps, Double, ()) { indices_step_monotonically<double>(); }
RC_GTEST_PROP(MonotoneSteps, Float, ()) { indices_step_monotonically<float>(); }

}  // namespace
}  // namespace celldda::props
