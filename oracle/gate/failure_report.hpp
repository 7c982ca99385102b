// What the gate prints when exact mode differs from the oracle: the ray in hex floats, the
// two lists side by side from the first difference, and one command line that reproduces it.
#pragma once

#include <cstdint>
#include <string>

#include "comparison.hpp"
#include "gate_corpus.hpp"

namespace celldda::gate {

/// The report for corpus ray `number`, whose exact-mode answer differs from the oracle's.
template <class T>
std::string failure_report(std::uint64_t number, const CorpusRay& ray, const LibraryAnswer<T>& library,
                           const RoundedAnswer<T>& oracle, const Comparison& comparison);

}  // namespace celldda::gate
