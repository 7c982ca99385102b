// A geometric check of an oracle answer against contract section 3, done with CGAL's exact
// kernel and the half-open box definitions, not with the oracle's own floor arithmetic.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "celldda/ray.hpp"
#include "celldda_oracle/oracle.hpp"

namespace celldda::oracle_test {

/// Everything the contract says about a traced ray that can be checked without recomputing
/// the traversal:
/// - the list is contiguous: it enters at t0, exits at t1 (unless cut), each exit is the next
///   entry, no entry runs backwards, no box appears twice, origins are multiples of 2^L,
///   and each axis moves monotonically, at most one block per step;
/// - the segment piece of every entry lies in the entry's closed box, and the point at the
///   piece's midpoint (or its instant) lies in the half-open box;
/// - no box the segment enters (meets in its interior) is missing;
/// - a zero-length entry comes only from a tie of a + and a - axis, or at t1 from a + axis
///   on a boundary, or at t0 from a - axis on a boundary, or from t0 == t1; and between
///   two entries of positive length the axes that step all move the same way.
/// Returns one line per problem found; empty when the answer passes.
std::vector<std::string> check_traversal(const std::array<double, 8>& ray, Grid grid,
                                         const oracle::Answer& answer);

}  // namespace celldda::oracle_test
