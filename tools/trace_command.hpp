// `celldda trace`: the contract's text interface (section 5) to the library.
#pragma once

namespace celldda::tool {

/// Runs `trace` with the arguments after the subcommand name; returns the exit status.
int run_trace(int argc, char** argv);

/// The text of `celldda trace --help`.
extern const char* const trace_usage;

}  // namespace celldda::tool
