// Test support: what every mode's list promises about its times (contract section 3, and
// fast_dda.hpp's "clamped into [t0, t1]"): the first entry enters at t0, the last exits at
// t1, every time lies in [t0, t1], each entry's exit is the next one's enter, and no entry
// exits before it enters. Bit-exact comparisons: these are identities, not approximations.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "celldda/ray.hpp"

namespace celldda::testing {

/// "" when `entries` (an untruncated list of `ray`) keeps those promises, else the first
/// broken one with the entry and the values involved in %a.
template <class T>
std::string range_problem(const Ray<T>& ray, const std::vector<Entry<T>>& entries) {
  char text[200];
  const auto problem = [&](const char* what, std::size_t i) {
    const Entry<T>& e = entries[i];
    std::snprintf(text, sizeof text, "entry %zu (%d %d %d %a %a) %s; t0 %a t1 %a", i, e.ijk[0],
                  e.ijk[1], e.ijk[2], double(e.t_enter), double(e.t_exit), what, double(ray.t0),
                  double(ray.t1));
    return std::string(text);
  };
  if (entries.empty()) return "no entry";
  if (entries.front().t_enter != ray.t0) return problem("does not enter at t0", 0);
  if (entries.back().t_exit != ray.t1) return problem("does not exit at t1", entries.size() - 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry<T>& e = entries[i];
    if (!(e.t_enter >= ray.t0 && e.t_exit <= ray.t1)) return problem("is outside [t0, t1]", i);
    if (!(e.t_enter <= e.t_exit)) return problem("exits before it enters", i);
    if (i + 1 < entries.size() && e.t_exit != entries[i + 1].t_enter)
      return problem("does not exit where the next entry enters", i);
  }
  return "";
}

/// Whether some crossing (an exit that is not the last) happens exactly at t0 or t1: a list
/// that tests the range's edges.
template <class T>
bool crossing_on_an_end(const Ray<T>& ray, const std::vector<Entry<T>>& entries) {
  for (std::size_t i = 0; i + 1 < entries.size(); ++i)
    if (entries[i].t_exit == ray.t0 || entries[i].t_exit == ray.t1) return true;
  return false;
}

}  // namespace celldda::testing
