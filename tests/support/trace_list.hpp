// Test support: a traversal as a list, and lists as text the failure messages can show.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "celldda/trace.hpp"

namespace celldda::testing {

/// A traced list and how the trace ended.
template <class T>
struct TracedList {
  TraceResult result;
  std::vector<Entry<T>> entries;
};

template <class T>
TracedList<T> trace_list(const Ray<T>& ray, Grid grid, Mode mode = Mode::exact,
                         std::uint64_t max_entries = 1u << 20) {
  TracedList<T> list;
  list.result = trace(ray, grid, mode, max_entries, [&](const Entry<T>& e) { list.entries.push_back(e); });
  return list;
}

/// One entry a line, in the trace format ("i j k t_enter t_exit", %a).
template <class T>
std::string to_text(const std::vector<Entry<T>>& entries) {
  std::string text;
  char line[160];
  for (const Entry<T>& e : entries) {
    std::snprintf(line, sizeof line, "%d %d %d %a %a\n", e.ijk[0], e.ijk[1], e.ijk[2],
                  static_cast<double>(e.t_enter) + 0.0, static_cast<double>(e.t_exit) + 0.0);
    text += line;
  }
  return text;
}

/// The ray in hex floats, for failure messages that reproduce.
template <class T>
std::string ray_text(const Ray<T>& r) {
  char line[400];
  std::snprintf(line, sizeof line, "%a %a %a %a %a %a %a %a", double(r.origin[0]), double(r.origin[1]),
                double(r.origin[2]), double(r.direction[0]), double(r.direction[1]),
                double(r.direction[2]), double(r.t0), double(r.t1));
  return line;
}

/// The convention, the precision and the ray in hex floats: one ray of a test that runs both.
template <class T>
std::string ray_label(const Ray<T>& ray, Convention convention) {
  return std::string(convention == Convention::cell ? "cell " : "node ") +
         (sizeof(T) == 4 ? "float " : "double ") + ray_text(ray);
}

}  // namespace celldda::testing
