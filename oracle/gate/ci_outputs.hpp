// The gate's outputs for CI: a JUnit XML file (one test case per candidate, category, grid and
// precision) and failing rays saved as case files in the oracle/cases/ format.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "failure_report.hpp"
#include "tally.hpp"

namespace celldda::gate {

/// The JUnit XML of a run: a <testsuite> per candidate, a <testcase> per (category, grid,
/// precision) it ran, failing with the case's first failing ray (shrunk), the two lists from
/// the first difference and the command that reproduces it.
std::string junit_xml(const Tally& tally, const std::vector<std::string>& names,
                      const std::map<CaseKey, Failure>& failures, double seconds);

/// Writes `failure`'s shrunk ray to DIR/NAME-CATEGORY-NUMBER.txt: a '#' provenance line, then
/// the ray line, as in oracle/cases/. False with `error` set when it cannot.
bool save_failure_case(const std::string& directory, const Failure& failure, const std::string& candidate_name,
                       std::uint64_t seed, std::string& error);

}  // namespace celldda::gate
