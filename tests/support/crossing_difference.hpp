// Test support: one ray's zero crossing (celldda/tree/zero_crossing.hpp) against the oracle's
// tree reference (TreeReference::zero_crossing: its own exact voxel list, values read through
// OpenVDB), as text: "" when they agree, else the first field that differs with both sides, times
// in %a. What the zero-crossing tests and the gate's tree stage compare. Include only where
// OpenVDB and the oracle are linked.
#pragma once

#include <cstdio>
#include <ios>
#include <sstream>
#include <string>

#include "celldda/ray_error.hpp"
#include "celldda/tree/zero_crossing.hpp"
#include "celldda_oracle_trees/tree_reference.hpp"

namespace celldda::testing {

namespace detail {

template <class T>
std::string crossing_entry_text(const Index3& ijk, T t_enter, T t_exit) {
  char text[128];
  std::snprintf(text, sizeof text, "%d %d %d %a %a", ijk[0], ijk[1], ijk[2], double(t_enter), double(t_exit));
  return text;
}

template <class T>
std::string crossing_entry_difference(const char* what, const tree::ActiveEntry<T>& got,
                                      const oracle::ExactEntry& want) {
  const T enter = oracle::trees::rounded<T>(want.t_enter), exit = oracle::trees::rounded<T>(want.t_exit);
  if (got.ijk == want.ijk && got.t_enter == enter && got.t_exit == exit) return "";
  return std::string(what) + ": got " + crossing_entry_text(got.ijk, got.t_enter, got.t_exit) + ", expected " +
         crossing_entry_text(want.ijk, enter, exit);
}

template <class Value>
std::string value_difference(const char* what, const Value& got, const Value& want) {
  if (got == want || (got != got && want != want)) return "";  // NaN and NaN agree
  std::ostringstream text;
  text << std::hexfloat << what << ": got " << got << ", expected " << want;
  return text.str();
}

}  // namespace detail

/// "" when the library's crossing `got` says what the reference `want` says (the same rays
/// met, start voxel, start time and value, outcome, crossing and before voxels with their
/// times and values), else the first difference.
template <class T, class Value>
std::string crossing_difference(const tree::ZeroCrossing<T, Value>& got,
                                const oracle::trees::ExactCrossing<Value>& want) {
  using tree::CrossingOutcome;
  if (got.error != RayError::none) return std::string("error: got '") + describe(got.error) + "'";
  if ((got.outcome != CrossingOutcome::missed) != want.started)
    return std::string("the ray ") + (want.started ? "meets" : "misses") + " the tree's bounds, but the outcome is " +
           (got.outcome == CrossingOutcome::missed ? "missed" : "not missed");
  if (!want.started) return "";
  const T t_start = oracle::trees::rounded<T>(want.start.t_enter);
  std::string d;
  if (got.start_ijk != want.start.ijk || got.t_start != t_start) {
    char text[160];
    std::snprintf(text, sizeof text, "start: got %d %d %d at %a, expected %d %d %d at %a", got.start_ijk[0],
                  got.start_ijk[1], got.start_ijk[2], double(got.t_start), want.start.ijk[0], want.start.ijk[1],
                  want.start.ijk[2], double(t_start));
    return text;
  }
  d = detail::value_difference("start value", got.start_value, want.start_value);
  if (!d.empty()) return d;
  if ((got.outcome == CrossingOutcome::found) != want.found)
    return std::string("outcome: got ") + (got.outcome == CrossingOutcome::found ? "found" : "none") +
           ", expected " + (want.found ? "found" : "none");
  if (!want.found) return "";
  d = detail::crossing_entry_difference("crossing", got.crossing.entry, want.crossing);
  if (d.empty()) d = detail::value_difference("crossing value", got.crossing.value, want.value);
  if (d.empty() && got.has_before != want.has_before)
    d = std::string("before: got ") + (got.has_before ? "one" : "none") + ", expected " +
        (want.has_before ? "one" : "none");
  if (d.empty() && want.has_before) {
    d = detail::crossing_entry_difference("before", got.before.entry, want.before);
    if (d.empty()) d = detail::value_difference("before value", got.before.value, want.before_value);
  }
  return d;
}

}  // namespace celldda::testing
