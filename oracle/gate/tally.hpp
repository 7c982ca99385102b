// The gate's summary: counts per mode and category, merged across threads, printed as a
// text table, Markdown and JSON.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "celldda/exact/path_counts.hpp"
#include "celldda/trace.hpp"
#include "candidate.hpp"
#include "comparison.hpp"
#include "gate_corpus.hpp"

namespace celldda::gate {

/// What one (candidate, category) cell of the table counts.
struct Counts {
  std::uint64_t rays = 0;
  std::uint64_t rejected = 0;               ///< rays the oracle rejected
  std::uint64_t rejection_mismatches = 0;   ///< rejected or accepted differently
  std::uint64_t identical = 0;              ///< lists and times identical
  std::uint64_t identical_ignoring_zero_length = 0;  ///< of traced rays
  std::uint64_t missing_cell = 0;
  std::uint64_t spurious_cell = 0;
  std::uint64_t worst_ulps = 0;             ///< over rays whose positive-length lists match
  // An outside candidate's misbehaviour (zero for the linked-in ones):
  std::uint64_t unparsable = 0;  ///< rays whose answer could not be read (Fault::unparsable)
  std::uint64_t missing = 0;     ///< rays never answered (Fault::missing)
  std::uint64_t crashes = 0;     ///< times it exited with a status above 1 or died of a signal
  std::uint64_t hangs = 0;       ///< times it was killed at the batch timeout
  std::uint64_t extra = 0;       ///< answers for no ray due

  void add(const Comparison& c);
  void add(const BatchEvents& events);
  Counts& operator+=(const Counts& o);
  /// Rays this candidate got wrong: any difference at all.
  std::uint64_t differences() const { return rays - identical; }
  /// Identical on every ray, and never crashed, hung or said too much.
  bool conforms() const { return differences() == 0 && crashes == 0 && hangs == 0 && extra == 0; }
};

/// A JUnit test case: one candidate on one category at one grid and precision.
struct CaseKey {
  std::size_t candidate = 0;
  Category category = Category::uniform;
  Convention convention = Convention::cell;
  text::Precision precision = text::Precision::float64;
  unsigned level = 0;
  bool operator<(const CaseKey& o) const {
    return std::tie(candidate, category, convention, precision, level) <
           std::tie(o.candidate, o.category, o.convention, o.precision, o.level);
  }
};

/// What a test case counts, and its first failing ray (the lowest number), kept to be shrunk.
struct CaseCounts {
  std::uint64_t rays = 0;
  std::uint64_t failures = 0;  ///< rays not identical
  std::uint64_t events = 0;    ///< crashes, hangs and extra answers
  std::uint64_t first_failure = UINT64_MAX;
  CorpusRay first_failing_ray;
  void add_failure(std::uint64_t number, const CorpusRay& ray);
  CaseCounts& operator+=(const CaseCounts& o);
};

/// The whole table: one row set per candidate, in the order the candidates were given.
struct Tally {
  explicit Tally(std::size_t candidates = 0) : counts(candidates) {}
  std::vector<std::array<Counts, category_count>> counts;
  exact::PathCounts exact_paths;  ///< exact mode's fallbacks over the run
  std::map<CaseKey, CaseCounts> cases;  ///< per candidate, category, grid and precision

  Tally& operator+=(const Tally& o);
  Counts candidate_total(std::size_t candidate) const;
  std::uint64_t rays() const { return counts.empty() ? 0 : candidate_total(0).rays; }
};

/// The table as aligned text (stdout), Markdown and JSON; `names` names the candidates. The
/// misbehaviour columns are shown when `outside` (an outside candidate ran).
std::string format_text(const Tally& tally, const std::vector<std::string>& names, bool outside);
std::string format_markdown(const Tally& tally, const std::vector<std::string>& names, bool outside,
                            const std::string& heading);
/// `extra_members`: more members of the JSON object ("\"name\": value, ..."), or "".
std::string format_json(const Tally& tally, const std::vector<std::string>& names, std::uint64_t seed,
                        double seconds, const std::string& extra_members = "");

}  // namespace celldda::gate
