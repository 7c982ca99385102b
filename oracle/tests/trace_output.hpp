// The trace text of oracle answers, printed with the shared printers of trace_text.hpp, as
// a string the tests can compare with an expected-output file.
#pragma once

#include <string>
#include <vector>

#include "celldda/ray.hpp"
#include "celldda/trace_text.hpp"
#include "ray_file.hpp"

namespace celldda::oracle_test {

/// What `celldda-oracle trace` prints for `rays` (without --exact).
std::string trace_text(const std::vector<RayLine>& rays, Grid grid, text::Precision precision,
                       std::size_t max_entries);

}  // namespace celldda::oracle_test
