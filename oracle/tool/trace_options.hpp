// The command line of `celldda-oracle trace`, the same options as `celldda trace` plus --exact.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "celldda/ray.hpp"
#include "celldda/trace_text.hpp"

namespace celldda::oracle_tool {

/// What `trace` was asked to do.
struct TraceOptions {
  Grid grid;                                             ///< --convention, --level
  text::Precision precision = text::Precision::float64;  ///< --precision
  std::size_t max_cells = 1000000;                       ///< --max-cells: the cap per ray
  bool exact = false;                                    ///< --exact: times as p/q
  std::vector<std::string> inputs;                       ///< files; "-" or none is stdin
};

/// How parsing went.
enum class ParseResult {
  run,   ///< options hold a command to run
  help,  ///< --help was asked for
  bad,   ///< `error` says what is wrong
};

/// Parses the arguments that follow `trace`.
ParseResult parse_trace_options(const std::vector<std::string>& args, TraceOptions& options,
                                std::string& error);

/// The text printed by `celldda-oracle trace --help`.
extern const char* const trace_usage;

}  // namespace celldda::oracle_tool
