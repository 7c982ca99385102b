// How an approximate answer (seed or fast mode) differs from the oracle's, as RapidCheck tags:
// the properties on those modes count differences instead of failing on them.
#pragma once

#include <string>
#include <vector>

#include "oracle_list.hpp"

namespace celldda::props {

/// The kinds of difference of `got` from `expected`, each at most once, in this order:
/// "agrees" alone when the answers are identical; else any of "error differs", "truncation
/// differs", "missing cell" (a cell with positive length in expected is absent), "spurious
/// cell" (a cell with positive length in got is not in expected), "order" (the same cells of
/// positive length in another sequence), "zero-length difference" (the zero-length entries
/// differ), and one "time error" tag giving the largest difference in ulps of T between the
/// times of entries the two lists share (same index at the same position).
template <class T>
std::vector<std::string> classify_difference(const List<T>& got, const List<T>& expected);

}  // namespace celldda::props
