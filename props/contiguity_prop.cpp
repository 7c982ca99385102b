// Coverage and contiguity (contract section 3): the list enters at t0 in the cell that holds
// the exact point at t0, exits at t1 (unless cut) in the cell that holds the point at t1,
// each entry exits where the next enters, times never decrease, consecutive entries differ
// and no cell appears twice. Exact mode, any convention and level; the end cells come from
// exact arithmetic here (exact_checks.hpp), not from the oracle.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <set>
#include <string>

#include "exact_checks.hpp"
#include "generators.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

template <class T>
std::string contiguity_problem(const Ray<T>& ray, Grid grid, const List<T>& list) {
  if (list.error != RayError::none) return std::string("rejected: ") + describe(list.error);
  if (list.entries.empty()) return "an empty list";
  if (!(list.entries.front().t_enter == ray.t0)) return "the first entry does not enter at t0";
  if (!list.truncated && !(list.entries.back().t_exit == ray.t1))
    return "the last entry does not exit at t1";
  if (list.entries.front().ijk != block_at(ray, grid, exact_value(ray.t0)))
    return "the first entry is not the cell that holds the point at t0";
  if (!list.truncated && list.entries.back().ijk != block_at(ray, grid, exact_value(ray.t1)))
    return "the last entry is not the cell that holds the point at t1";
  std::set<Index3> seen;
  for (std::size_t i = 0; i < list.entries.size(); ++i) {
    const Entry<T>& e = list.entries[i];
    const std::string at = " at entry " + std::to_string(i);
    if (!(e.t_enter <= e.t_exit)) return "an entry runs backwards" + at;
    if (!seen.insert(e.ijk).second) return "a cell appears twice" + at;
    if (i + 1 == list.entries.size()) break;
    if (!(e.t_exit == list.entries[i + 1].t_enter))
      return "an exit is not the next entry's enter" + at;
  }
  return "";
}

template <class T>
void list_is_contiguous() {
  const Ray<T> ray = *any_ray<T>();
  const Grid grid = *props::grid();
  require_no_problem(grid, contiguity_problem(ray, grid, library_list(ray, grid, Mode::exact)));
}

RC_GTEST_PROP(Contiguity, Double, ()) { list_is_contiguous<double>(); }
RC_GTEST_PROP(Contiguity, Float, ()) { list_is_contiguous<float>(); }

}  // namespace
}  // namespace celldda::props
