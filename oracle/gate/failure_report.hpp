// What the gate prints for a candidate's failing ray: the ray as found and as shrunk, each in
// hex floats and in the shortest decimals that read back, the two lists side by side from the
// first difference, and one command line that reproduces it.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "candidate.hpp"
#include "comparison.hpp"
#include "gate_corpus.hpp"
#include "shrink.hpp"

namespace celldda::gate {

/// One failing ray of one candidate, found and shrunk.
struct Failure {
  std::size_t candidate = 0;
  std::uint64_t number = 0;       ///< the ray's number in the run
  CorpusRay original;
  std::array<double, 8> shrunk{};  ///< equal to original.values when not shrunk
  bool was_shrunk = false;        ///< false: beyond --shrink per category
  FailureShape shape;
  std::string lists;      ///< the two lists of the shrunk ray from the first difference
  std::string reproduce;  ///< the command line that shows the difference
};

/// The two lists side by side from the first difference (or the fault or the rejections).
template <class T>
std::string side_by_side(const CandidateAnswer<T>& candidate, const RoundedAnswer<T>& oracle,
                         const Comparison& comparison);

/// `diff <(echo RAY | CANDIDATE) <(echo RAY | celldda-oracle trace ...)`.
std::string reproduce_line(const Candidate& candidate, const CorpusRay& ray, const std::array<double, 8>& values,
                           std::uint64_t max_cells);

/// Eight values as "%a ..." and as shortest decimals.
std::string hex_values(const std::array<double, 8>& values);
std::string decimal_values(const std::array<double, 8>& values, bool is_float);

/// The whole report of `failure`, for the terminal and the JUnit file.
std::string failure_report(const Failure& failure, const std::string& candidate_name);

}  // namespace celldda::gate
