#include "comparison.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <limits>

namespace celldda::gate {

template <class T>
RoundedAnswer<T> round_answer(const oracle::Answer& answer) {
  RoundedAnswer<T> rounded;
  rounded.error = answer.error;
  rounded.truncated = answer.truncated;
  rounded.entries.reserve(answer.entries.size());
  rounded.zero_length.reserve(answer.entries.size());
  for (const oracle::ExactEntry& e : answer.entries) {
    if constexpr (std::is_same_v<T, float>)
      rounded.entries.push_back({e.ijk, oracle::round_to_float(e.t_enter), oracle::round_to_float(e.t_exit)});
    else
      rounded.entries.push_back({e.ijk, oracle::round_to_double(e.t_enter), oracle::round_to_double(e.t_exit)});
    rounded.zero_length.push_back(rounded.entries.back().t_enter == rounded.entries.back().t_exit);
  }
  return rounded;
}

template <class T>
std::uint64_t ulp_distance(T a, T b) {
  using Bits = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  // Map the sign-magnitude bit patterns onto one ordered line: -0 and +0 meet at 0.
  const auto ordered = [](T x) {
    Bits bits;
    std::memcpy(&bits, &x, sizeof bits);
    return static_cast<std::int64_t>(bits < 0 ? std::numeric_limits<Bits>::min() - bits : bits);
  };
  const std::int64_t x = ordered(a), y = ordered(b);
  return x > y ? static_cast<std::uint64_t>(x - y) : static_cast<std::uint64_t>(y - x);
}

namespace {

bool less(const Index3& a, const Index3& b) { return a < b; }

std::vector<Index3> sorted_indices(const std::vector<Index3>& cells) {
  std::vector<Index3> sorted = cells;
  std::sort(sorted.begin(), sorted.end(), less);
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  return sorted;
}

bool has_element_outside(const std::vector<Index3>& a, const std::vector<Index3>& b) {
  std::vector<Index3> outside;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(outside), less);
  return !outside.empty();
}

}  // namespace

template <class T>
Comparison compare(const LibraryAnswer<T>& library, const RoundedAnswer<T>& oracle) {
  Comparison c;
  if (oracle.error != RayError::none || library.result.error != RayError::none) {
    c.rejected = oracle.error != RayError::none;
    c.rejection_differs = library.result.error != oracle.error;
    c.identical = c.identical_cells = c.identical_ignoring_zero_length = !c.rejection_differs;
    return c;
  }
  const auto& lib = library.entries;
  const auto& ref = oracle.entries;
  std::vector<Index3> lib_cells, ref_cells, lib_long, ref_long;
  std::vector<std::size_t> lib_long_at, ref_long_at;
  for (std::size_t i = 0; i < lib.size(); ++i) {
    lib_cells.push_back(lib[i].ijk);
    if (lib[i].t_enter != lib[i].t_exit) lib_long.push_back(lib[i].ijk), lib_long_at.push_back(i);
  }
  for (std::size_t i = 0; i < ref.size(); ++i) {
    ref_cells.push_back(ref[i].ijk);
    if (!oracle.zero_length[i]) ref_long.push_back(ref[i].ijk), ref_long_at.push_back(i);
  }
  c.identical_cells = lib_cells == ref_cells && library.result.truncated == oracle.truncated;
  c.identical_ignoring_zero_length = lib_long == ref_long;
  const std::vector<Index3> lib_set = sorted_indices(lib_cells), ref_set = sorted_indices(ref_cells);
  c.missing_cell = has_element_outside(ref_set, lib_set);
  c.spurious_cell = has_element_outside(lib_set, ref_set);

  c.identical = c.identical_cells;
  c.first_difference = std::min(lib.size(), ref.size());
  for (std::size_t i = 0; i < std::min(lib.size(), ref.size()); ++i) {
    if (lib[i].ijk != ref[i].ijk || lib[i].t_enter != ref[i].t_enter || lib[i].t_exit != ref[i].t_exit) {
      c.identical = false;
      c.first_difference = i;
      break;
    }
  }
  if (c.identical_ignoring_zero_length) {
    c.times_compared = true;
    for (std::size_t k = 0; k < lib_long_at.size(); ++k) {
      const Entry<T>& a = lib[lib_long_at[k]];
      const Entry<T>& b = ref[ref_long_at[k]];
      c.worst_ulps = std::max({c.worst_ulps, ulp_distance(a.t_enter, b.t_enter), ulp_distance(a.t_exit, b.t_exit)});
    }
  }
  return c;
}

Comparison faulted(Fault fault) {
  Comparison c;
  c.fault = fault;
  return c;
}

template RoundedAnswer<float> round_answer<float>(const oracle::Answer&);
template RoundedAnswer<double> round_answer<double>(const oracle::Answer&);
template Comparison compare<float>(const LibraryAnswer<float>&, const RoundedAnswer<float>&);
template Comparison compare<double>(const LibraryAnswer<double>&, const RoundedAnswer<double>&);
template std::uint64_t ulp_distance<float>(float, float);
template std::uint64_t ulp_distance<double>(double, double);

}  // namespace celldda::gate
