// Shrinking a failing ray: a simpler ray that fails the same way, for the report and for a
// regression case. Candidates are tried in rounds, one kind of simplification a round (a
// shorter [t0, t1], components set to 0, to simple fractions, to fewer significant bits, to
// smaller magnitudes), each round as one batch (one process for an outside candidate); the
// first that keeps the failure's shape is taken and the rounds start over, until none does.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "answer_stream.hpp"
#include "comparison.hpp"

namespace celldda::gate {

/// How an answer fails: what a shrunk ray must keep. The first differing entry's kind, not its
/// values (shrinking moves the ray, so the cells and times move with it).
struct FailureShape {
  enum class Kind : std::uint8_t {
    fault,              ///< unparsable or unanswered (see fault)
    rejection,          ///< rejected by one side only, or for another reason
    cell,               ///< the first differing entry has another cell
    t_enter,            ///< same cell, another entry time
    t_exit,             ///< same cell and entry time, another exit time
    candidate_shorter,  ///< the candidate's list ends where the oracle's goes on
    candidate_longer,   ///< the candidate's list goes on where the oracle's ends
    truncation,         ///< same entries, cut differently
  };
  Kind kind = Kind::cell;
  Fault fault = Fault::none;
  bool operator==(const FailureShape& o) const { return kind == o.kind && fault == o.fault; }
  bool operator!=(const FailureShape& o) const { return !(*this == o); }
};

/// The shape of a failing answer (`comparison` not identical).
template <class T>
FailureShape shape_of(const std::vector<Entry<T>>& candidate, const RoundedAnswer<T>& oracle,
                      const Comparison& comparison);
/// A human-readable name of a shape: "first differing entry has another cell", ...
std::string describe(const FailureShape& shape);

/// The shapes of a batch of rays' failures; nullopt where the answer is identical.
using EvaluateBatch =
    std::function<std::vector<std::optional<FailureShape>>(const std::vector<std::array<double, 8>>& rays)>;

/// The simplest ray found that fails with `shape`, starting from `ray` (values in float when
/// `is_float`), after at most `max_evaluations` rays evaluated.
std::array<double, 8> shrink_ray(const std::array<double, 8>& ray, bool is_float, const FailureShape& shape,
                                 const EvaluateBatch& evaluate, std::size_t max_evaluations);

/// The shortest decimal that reads back (strtod, or strtof when `is_float`) as `value`.
std::string shortest_decimal(double value, bool is_float);

}  // namespace celldda::gate
