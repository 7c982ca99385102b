// Zero-length entries come only from the contract's rules (section 3), checked on exact times
// recomputed from the list's own steps (exact_checks.hpp), not from the oracle:
//  - the axes of one step cross at the same exact time (a same-sign tie is a diagonal jump);
//  - no step moves a + axis and a - axis together: the zero-length entry between is missing;
//  - an entry of exact length zero is a mixed-sign tie (entered by + axes, left by - axes),
//    a start on a boundary crossed in - (t0), an end on a boundary crossed in + (t1), or the
//    one entry of t0 == t1;
//  - every reported time is its exact time correctly rounded in T.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "exact_checks.hpp"
#include "generators.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

// The tag of a zero-length entry, or "" when it breaks the rules.
const char* zero_length_kind(std::size_t i, std::size_t n, bool truncated,
                             const std::vector<Transition>& steps) {
  if (n == 1) return "t0 == t1";
  const bool entered_by_plus = i > 0 && steps[i - 1].minus_axes == 0;
  const bool left_by_minus = i + 1 < n && steps[i].plus_axes == 0;
  if (i == 0) return left_by_minus ? "zero-length start" : "";
  if (i + 1 == n) return !truncated && entered_by_plus ? "zero-length end" : "";
  return entered_by_plus && left_by_minus ? "mixed-sign tie" : "";
}

// Checks the list; the kinds of zero-length entry met go into `kinds`.
template <class T>
std::string zero_length_problem(const Ray<T>& ray, Grid grid, const List<T>& list,
                                std::set<std::string>& kinds) {
  const std::vector<Entry<T>>& e = list.entries;
  const std::size_t n = e.size();
  if (list.error != RayError::none || n == 0) return "no list";
  std::vector<Transition> steps;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto step = transition(ray, grid, e[i].ijk, e[i + 1].ijk);
    const std::string at = " (entry " + std::to_string(i) + " to " + std::to_string(i + 1) + ")";
    if (!step) return "not a step" + at;
    if (!step->simultaneous) return "axes stepping together cross at different times" + at;
    if (step->plus_axes != 0 && step->minus_axes != 0)
      return "a + and a - axis step together: the zero-length entry between them is missing" + at;
    steps.push_back(*step);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const mpq_class enter = i == 0 ? exact_value(ray.t0) : steps[i - 1].time;
    const bool exit_known = i + 1 < n || !list.truncated;
    const mpq_class exit = i + 1 < n ? steps[i].time : exact_value(ray.t1);
    const std::string at =
        " at entry " + std::to_string(i) + ": " + testing::to_text(std::vector<Entry<T>>{e[i]});
    if (enter < exact_value(ray.t0) || (exit_known && exit > exact_value(ray.t1)))
      return "a crossing outside [t0, t1]" + at;
    if (exit_known && enter > exit) return "exact times run backwards" + at;
    if (e[i].t_enter != round_to<T>(enter) || (exit_known && e[i].t_exit != round_to<T>(exit)))
      return "a time is not its exact crossing time rounded" + at;
    if (!exit_known || enter != exit) continue;
    const char* kind = zero_length_kind(i, n, list.truncated, steps);
    if (*kind == '\0') return "a zero-length entry the contract does not allow" + at;
    kinds.insert(kind);
  }
  return "";
}

template <class T>
void zero_length_entries_follow_the_rules() {
  const Ray<T> ray = *any_ray<T>();
  const Grid grid = *props::grid();
  std::set<std::string> kinds;
  require_no_problem(grid,
                     zero_length_problem(ray, grid, library_list(ray, grid, Mode::exact), kinds));
  for (const std::string& kind : kinds) RC_TAG(kind);
}

RC_GTEST_PROP(ZeroLength, Double, ()) { zero_length_entries_follow_the_rules<double>(); }
RC_GTEST_PROP(ZeroLength, Float, ()) { zero_length_entries_follow_the_rules<float>(); }

}  // namespace
}  // namespace celldda::props
