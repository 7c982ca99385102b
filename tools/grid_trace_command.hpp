// `celldda trace --grid FILE`: the tree queries (lib/include/celldda/tree/tree_queries.hpp) on
// one grid of an OpenVDB or NanoVDB file, for rays given as text (contract section 11).
#pragma once

namespace celldda::tool {

/// Runs `trace --grid ...` with the arguments after `trace`; returns the exit status.
int run_grid_trace(int argc, char** argv);

/// The part of `celldda trace --help` about --grid.
extern const char* const grid_trace_usage;

}  // namespace celldda::tool
