// Failing a property case with a message that reproduces: RapidCheck prints the shrunk ray
// (show.hpp) and its seed; this adds the grid and what went wrong.
#pragma once

#include <rapidcheck.h>

#include <string>

#include "grids.hpp"

namespace celldda::props {

/// Fails the current case when `problem` is not empty.
inline void require_no_problem(Grid grid, const std::string& problem) {
  if (!problem.empty()) RC_FAIL(grid_text(grid) + ": " + problem);
}

}  // namespace celldda::props
