// The gate's summary: counts per mode and category, merged across threads, printed as a
// text table, Markdown and JSON.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "celldda/exact/path_counts.hpp"
#include "celldda/trace.hpp"
#include "comparison.hpp"
#include "gate_corpus.hpp"

namespace celldda::gate {

inline constexpr int mode_count = 3;  // exact, seed, fast: the Mode enum's order

/// What one (mode, category) cell of the table counts.
struct Counts {
  std::uint64_t rays = 0;
  std::uint64_t rejected = 0;               ///< rays the oracle rejected
  std::uint64_t rejection_mismatches = 0;   ///< rejected or accepted differently
  std::uint64_t identical = 0;              ///< lists and times identical
  std::uint64_t identical_ignoring_zero_length = 0;  ///< of traced rays
  std::uint64_t missing_cell = 0;
  std::uint64_t spurious_cell = 0;
  std::uint64_t worst_ulps = 0;             ///< over rays whose positive-length lists match

  void add(const Comparison& c);
  Counts& operator+=(const Counts& o);
  /// Rays this mode got wrong: any difference at all.
  std::uint64_t differences() const { return rays - identical; }
};

/// The whole table.
struct Tally {
  std::array<std::array<Counts, category_count>, mode_count> counts{};
  exact::PathCounts exact_paths;  ///< exact mode's fallbacks over the run

  Tally& operator+=(const Tally& o);
  Counts mode_total(int mode) const;
  std::uint64_t rays() const { return mode_total(0).rays; }
};

/// The table as aligned text (stdout), Markdown and JSON.
std::string format_text(const Tally& tally);
std::string format_markdown(const Tally& tally, const std::string& heading);
std::string format_json(const Tally& tally, std::uint64_t seed, double seconds);

}  // namespace celldda::gate
