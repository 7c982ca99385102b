// Correct rounding of exact rationals to IEEE binary64 and binary32: how the oracle turns an
// exact crossing time into the value an exact-mode traversal must report (contract section 4).
#pragma once

#include <CGAL/Exact_rational.h>

namespace celldda::oracle {

/// The double nearest to `value`, ties to even; subnormal results, signed zero for values
/// that round to zero and infinity past the overflow threshold, as IEEE-754 rounds.
double round_to_double(const CGAL::Exact_rational& value);

/// The float nearest to `value`, rounded once and directly: never through double, whose
/// first rounding can land exactly on a float midpoint and send the second one the wrong way.
float round_to_float(const CGAL::Exact_rational& value);

}  // namespace celldda::oracle
