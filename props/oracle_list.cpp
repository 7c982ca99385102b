#include "oracle_list.hpp"

#include <algorithm>
#include <cstdio>

namespace celldda::props {
namespace {

template <class T>
std::string entry_text(const std::vector<Entry<T>>& entries, std::size_t i) {
  if (i >= entries.size()) return "(none)\n";
  return testing::to_text(std::vector<Entry<T>>{entries[i]});
}

}  // namespace

template <class T>
List<T> library_list(const Ray<T>& ray, Grid grid, Mode mode, std::size_t cap) {
  testing::TracedList<T> traced = testing::trace_list(ray, grid, mode, cap);
  return {traced.result.error, traced.result.truncated, std::move(traced.entries)};
}

template <class T>
List<T> oracle_list(const Ray<T>& ray, Grid grid) {
  const oracle::Answer answer = oracle::trace(ray, grid, entry_cap);
  List<T> list{answer.error, answer.truncated, {}};
  list.entries.reserve(answer.entries.size());
  for (const oracle::ExactEntry& e : answer.entries)
    list.entries.push_back({e.ijk, round_to<T>(e.t_enter), round_to<T>(e.t_exit)});
  return list;
}

template <class T>
std::string first_difference(const List<T>& got, const List<T>& expected) {
  if (got.error != expected.error)
    return std::string("error: got '") + describe(got.error) + "', expected '" +
           describe(expected.error) + "'";
  if (got.truncated != expected.truncated)
    return got.truncated ? "got a truncated list, expected a whole one"
                         : "got a whole list, expected a truncated one";
  const std::size_t n = std::max(got.entries.size(), expected.entries.size());
  for (std::size_t i = 0; i < n; ++i) {
    const bool same = i < got.entries.size() && i < expected.entries.size() &&
                      got.entries[i].ijk == expected.entries[i].ijk &&
                      got.entries[i].t_enter == expected.entries[i].t_enter &&
                      got.entries[i].t_exit == expected.entries[i].t_exit;
    if (same) continue;
    char head[96];
    std::snprintf(head, sizeof head, "entry %zu of %zu (expected %zu):\n", i, got.entries.size(),
                  expected.entries.size());
    return head + ("  got      " + entry_text(got.entries, i)) +
           ("  expected " + entry_text(expected.entries, i));
  }
  return "";
}

#define CELLDDA_PROPS_ORACLE_LIST(T)                                        \
  template List<T> library_list<T>(const Ray<T>&, Grid, Mode, std::size_t); \
  template List<T> oracle_list<T>(const Ray<T>&, Grid);                     \
  template std::string first_difference<T>(const List<T>&, const List<T>&);
CELLDDA_PROPS_ORACLE_LIST(float)
CELLDDA_PROPS_ORACLE_LIST(double)
#undef CELLDDA_PROPS_ORACLE_LIST

}  // namespace celldda::props
