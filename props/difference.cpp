#include "difference.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <type_traits>

namespace celldda::props {
namespace {

// The position of v among all values of T in increasing order (-0 and +0 both at 0), so the
// distance between two positions is the distance in ulps.
template <class T>
std::int64_t ordinal(T v) {
  using Bits = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  Bits bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits >= 0 ? std::int64_t{bits} : -std::int64_t{bits & std::numeric_limits<Bits>::max()};
}

// Computed in unsigned arithmetic: positions of opposite signs can be 2^64 apart.
template <class T>
std::uint64_t ulp_distance(T a, T b) {
  const std::int64_t x = ordinal(a), y = ordinal(b);
  return x > y ? std::uint64_t(x) - std::uint64_t(y) : std::uint64_t(y) - std::uint64_t(x);
}

template <class T>
bool zero_length(const Entry<T>& e) {
  return e.t_enter == e.t_exit;
}

template <class T>
std::vector<Index3> positive_cells(const List<T>& list) {
  std::vector<Index3> cells;
  for (const Entry<T>& e : list.entries)
    if (!zero_length(e)) cells.push_back(e.ijk);
  return cells;
}

template <class T>
std::set<Index3> cells_of(const List<T>& list, bool zero_length_ones) {
  std::set<Index3> cells;
  for (const Entry<T>& e : list.entries)
    if (zero_length(e) == zero_length_ones) cells.insert(e.ijk);
  return cells;
}

bool contains_all(const std::set<Index3>& all, const std::vector<Index3>& some) {
  return std::all_of(some.begin(), some.end(), [&](const Index3& c) { return all.count(c) != 0; });
}

std::string time_error_tag(std::uint64_t ulps) {
  if (ulps == 1) return "time error 1 ulp";
  if (ulps == 2) return "time error 2 ulps";
  if (ulps <= 16) return "time error 3-16 ulps";
  if (ulps <= 1024) return "time error 17-1024 ulps";
  return "time error > 1024 ulps";
}

}  // namespace

template <class T>
std::vector<std::string> classify_difference(const List<T>& got, const List<T>& expected) {
  if (first_difference(got, expected).empty()) return {"agrees"};
  std::vector<std::string> tags;
  if (got.error != expected.error) return {"error differs"};
  if (got.truncated != expected.truncated) tags.push_back("truncation differs");

  std::set<Index3> got_all = cells_of(got, true), expected_all = cells_of(expected, true);
  const std::set<Index3> got_positive = cells_of(got, false),
                         expected_positive = cells_of(expected, false);
  got_all.insert(got_positive.begin(), got_positive.end());
  expected_all.insert(expected_positive.begin(), expected_positive.end());
  const std::vector<Index3> got_sequence = positive_cells(got),
                            expected_sequence = positive_cells(expected);
  const bool missing = !contains_all(got_all, expected_sequence);
  const bool spurious = !contains_all(expected_all, got_sequence);
  if (missing) tags.push_back("missing cell");
  if (spurious) tags.push_back("spurious cell");
  if (!missing && !spurious && got_sequence != expected_sequence) tags.push_back("order");
  if (cells_of(got, true) != cells_of(expected, true)) tags.push_back("zero-length difference");

  std::uint64_t worst = 0;
  const std::size_t shared = std::min(got.entries.size(), expected.entries.size());
  for (std::size_t i = 0; i < shared; ++i) {
    const Entry<T>& g = got.entries[i];
    const Entry<T>& e = expected.entries[i];
    if (g.ijk != e.ijk) continue;
    worst = std::max({worst, ulp_distance(g.t_enter, e.t_enter), ulp_distance(g.t_exit, e.t_exit)});
  }
  if (worst > 0) tags.push_back(time_error_tag(worst));
  return tags;
}

template std::vector<std::string> classify_difference<float>(const List<float>&,
                                                             const List<float>&);
template std::vector<std::string> classify_difference<double>(const List<double>&,
                                                              const List<double>&);

}  // namespace celldda::props
