// `celldda-oracle trace`: the exact traversal of every ray line of the inputs, printed in
// the text format of contract section 5.
#pragma once

#include "trace_options.hpp"

namespace celldda::oracle_tool {

/// Runs `trace` and returns its exit status: 0 when every ray was traced whole, 1 when one
/// was rejected, cut or unreadable, 2 when an input file cannot be opened (nothing is
/// traced then).
int run_trace(const TraceOptions& options);

}  // namespace celldda::oracle_tool
