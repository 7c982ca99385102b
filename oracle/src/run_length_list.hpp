// Run-length encoding of c(t) sampled piece by piece, with the caller's cap. Internal.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <gmpxx.h>

#include "celldda_oracle/oracle.hpp"

namespace celldda::oracle {

/// Builds the entry list from the pieces of [t0, t1] in increasing order (instants and the
/// open intervals between them), each with the value c takes on it.
class RunLengthList {
 public:
  explicit RunLengthList(std::size_t max_entries) : max_entries_(max_entries) {}

  /// Appends a piece with infimum `low` and supremum `high` on which c is `ijk`: it extends the
  /// last entry when c has not changed, else starts a new one. Returns false, and adds
  /// nothing, when a new entry would pass the cap: the list is then cut.
  bool add(const Index3& ijk, const mpq_class& low, const mpq_class& high) {
    if (!entries_.empty() && entries_.back().ijk == ijk) {
      entries_.back().t_exit = high;
      return true;
    }
    if (entries_.size() == max_entries_) {
      truncated_ = true;
      return false;
    }
    entries_.push_back({ijk, low, high});
    return true;
  }

  /// Makes room for about `count` entries (at most the cap), sparing the copies of exact
  /// times that growing the vector would make.
  void reserve(std::uint64_t count) {
    entries_.reserve(static_cast<std::size_t>(count < max_entries_ ? count : max_entries_));
  }

  bool truncated() const { return truncated_; }
  std::vector<ExactEntry>& entries() { return entries_; }

 private:
  std::size_t max_entries_;
  std::vector<ExactEntry> entries_;
  bool truncated_ = false;
};

}  // namespace celldda::oracle
