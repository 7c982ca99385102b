// How far one implementation's lists are from the exact ones (contract sections 3 and 4),
// gathered ray by ray over a ray set. The definitions the report prints:
//  - differs: the sequence of cells, zero-length entries included, is not the exact one
//    (a cut or rejected list differs too);
//  - differs ignoring zero-length: the same once the exact list's zero-length entries are
//    dropped, and from the implementation's list the entries of those cells and its own
//    zero-length entries (t_enter == t_exit) of cells the exact list does not hold for a
//    positive length (a correctly rounded positive length can round to zero: those stay);
//  - missing: some cell the exact traversal holds for a positive length is not listed;
//  - spurious: some listed cell is not in the exact list at all;
//  - time error: over the entries whose cell is in the exact list, the larger distance in ulps
//    (the ray's precision) of t_enter and t_exit from the exact times correctly rounded; a ray's
//    error is its worst entry's, and the report gives the median ray's and the worst ray's.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "celldda/exact/path_counts.hpp"
#include "celldda/ray.hpp"
#include "implementations.hpp"
#include "ulps.hpp"

namespace celldda::bench {

/// An exact entry with its times rounded to T, and whether it is exactly zero-length.
template <class T>
struct RoundedEntry {
  Index3 ijk{};
  T t_enter = 0;
  T t_exit = 0;
  bool zero_length = false;
};

struct IndexHash {
  std::size_t operator()(const Index3& c) const {
    std::uint64_t h = static_cast<std::uint32_t>(c[0]);
    h = h * 0x9e3779b97f4a7c15u ^ static_cast<std::uint32_t>(c[1]);
    h = h * 0x9e3779b97f4a7c15u ^ static_cast<std::uint32_t>(c[2]);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// The figures of one implementation on one ray set, in one convention and precision.
class ErrorFigures {
 public:
  /// Adds one ray: its exact list (not cut) and the implementation's.
  template <class T>
  void add(const std::vector<RoundedEntry<T>>& exact, const Traced<T>& traced) {
    ++rays_;
    const std::vector<Entry<T>>& listed = traced.entries;
    truncated_ += traced.outcome.truncated;
    rejected_ += traced.outcome.rejected;
    path_counts_ += traced.outcome.path_counts;
    const exact::PathCounts& p = traced.outcome.path_counts;
    with_fallback_ += p.rounding_fallbacks + p.tie_fallbacks + p.location_fallbacks > 0;

    std::unordered_map<Index3, std::size_t, IndexHash> exact_at;
    for (std::size_t i = 0; i < exact.size(); ++i) exact_at.emplace(exact[i].ijk, i);
    const bool cut = traced.outcome.truncated || traced.outcome.rejected;
    differs_ += cut || !same_cells(exact, listed);
    differs_ignoring_zero_length_ += cut || !same_positive_cells(exact, listed, exact_at);
    std::unordered_set<Index3, IndexHash> listed_cells;
    bool spurious = false;
    std::uint64_t worst = 0;
    bool timed = false;
    for (const Entry<T>& e : listed) {
      listed_cells.insert(e.ijk);
      const auto found = exact_at.find(e.ijk);
      if (found == exact_at.end()) {
        spurious = true;
        continue;
      }
      const RoundedEntry<T>& x = exact[found->second];
      worst = std::max({worst, ulps_between(e.t_enter, x.t_enter), ulps_between(e.t_exit, x.t_exit)});
      timed = true;
    }
    spurious_ += spurious;
    missing_ += std::any_of(exact.begin(), exact.end(), [&](const RoundedEntry<T>& x) {
      return !x.zero_length && listed_cells.count(x.ijk) == 0;
    });
    if (timed) worst_ulps_.push_back(worst);
  }

  std::uint64_t rays() const { return rays_; }
  std::uint64_t differs() const { return differs_; }
  std::uint64_t differs_ignoring_zero_length() const { return differs_ignoring_zero_length_; }
  std::uint64_t missing() const { return missing_; }
  std::uint64_t spurious() const { return spurious_; }
  std::uint64_t truncated() const { return truncated_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t rays_with_fallback() const { return with_fallback_; }
  const exact::PathCounts& path_counts() const { return path_counts_; }

  /// The median ray's time error (the lower median), 0 with no ray timed.
  std::uint64_t median_ulps() const {
    if (worst_ulps_.empty()) return 0;
    std::vector<std::uint64_t> sorted = worst_ulps_;
    std::nth_element(sorted.begin(), sorted.begin() + (sorted.size() - 1) / 2, sorted.end());
    return sorted[(sorted.size() - 1) / 2];
  }

  std::uint64_t worst_ulps() const {
    return worst_ulps_.empty() ? 0 : *std::max_element(worst_ulps_.begin(), worst_ulps_.end());
  }

 private:
  template <class T>
  static bool same_cells(const std::vector<RoundedEntry<T>>& exact,
                         const std::vector<Entry<T>>& listed) {
    return exact.size() == listed.size() &&
           std::equal(exact.begin(), exact.end(), listed.begin(),
                      [](const RoundedEntry<T>& x, const Entry<T>& e) { return x.ijk == e.ijk; });
  }

  template <class T>
  static bool same_positive_cells(const std::vector<RoundedEntry<T>>& exact,
                                  const std::vector<Entry<T>>& listed,
                                  const std::unordered_map<Index3, std::size_t, IndexHash>& exact_at) {
    const auto dropped = [&](const Entry<T>& e) {
      const auto found = exact_at.find(e.ijk);
      if (found != exact_at.end()) return exact[found->second].zero_length;
      return e.t_enter == e.t_exit;
    };
    std::size_t i = 0, j = 0;
    for (;;) {
      while (i < exact.size() && exact[i].zero_length) ++i;
      while (j < listed.size() && dropped(listed[j])) ++j;
      if (i == exact.size() || j == listed.size()) return i == exact.size() && j == listed.size();
      if (exact[i].ijk != listed[j].ijk) return false;
      ++i;
      ++j;
    }
  }

  std::uint64_t rays_ = 0;
  std::uint64_t differs_ = 0;
  std::uint64_t differs_ignoring_zero_length_ = 0;
  std::uint64_t missing_ = 0;
  std::uint64_t spurious_ = 0;
  std::uint64_t truncated_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t with_fallback_ = 0;
  exact::PathCounts path_counts_;
  std::vector<std::uint64_t> worst_ulps_;
};

}  // namespace celldda::bench
