// Float and double agree on a ray exactly representable in float: the traversal is a function
// of the exact values, so the index lists are identical. Times differ only in their rounding;
// the float run's must be the oracle's exact times rounded once to float (never the double
// times rounded again: that double rounding can differ, and the tag counts how often).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "generators.hpp"
#include "grids.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

Ray<double> widened(const Ray<float>& ray) {
  Ray<double> wide;
  for (int a = 0; a < 3; ++a) {
    wide.origin[a] = ray.origin[a];
    wide.direction[a] = ray.direction[a];
  }
  wide.t0 = ray.t0;
  wide.t1 = ray.t1;
  return wide;
}

std::string index_list_problem(const List<float>& narrow, const List<double>& wide) {
  if (narrow.error != wide.error) return "the precisions reject differently";
  if (narrow.truncated != wide.truncated || narrow.entries.size() != wide.entries.size())
    return "the lists have different lengths";
  for (std::size_t i = 0; i < narrow.entries.size(); ++i)
    if (narrow.entries[i].ijk != wide.entries[i].ijk)
      return "the index lists differ at entry " + std::to_string(i);
  return "";
}

bool double_rounding_differs(const List<float>& narrow, const List<double>& wide) {
  for (std::size_t i = 0; i < narrow.entries.size(); ++i)
    if (static_cast<float>(wide.entries[i].t_enter) != narrow.entries[i].t_enter) return true;
  return false;
}

RC_GTEST_PROP(PrecisionAgreement, FloatRayTracedInBoth, ()) {
  const Ray<float> ray = *any_ray<float>();
  bool double_rounding = false;
  for (Grid grid : reference_grids) {
    const List<float> narrow = library_list(ray, grid, Mode::exact);
    const List<double> wide = library_list(widened(ray), grid, Mode::exact);
    require_no_problem(grid, index_list_problem(narrow, wide));
    require_no_problem(grid, first_difference(narrow, oracle_list(ray, grid)));
    double_rounding = double_rounding || double_rounding_differs(narrow, wide);
  }
  RC_CLASSIFY(double_rounding, "rounding the double times to float would differ");
}

}  // namespace
}  // namespace celldda::props
