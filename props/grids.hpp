// The grids every oracle comparison covers: both conventions at the leaf level and two block
// levels (OpenVDB's leaf has 2^3 voxels a side; 2^7 is a lower internal node).
#pragma once

#include <array>
#include <sstream>
#include <string>

#include "celldda/ray.hpp"
#include "show.hpp"

namespace celldda::props {

inline constexpr std::array<Grid, 6> reference_grids{{
    {Convention::cell, 0},
    {Convention::cell, 3},
    {Convention::cell, 7},
    {Convention::node, 0},
    {Convention::node, 3},
    {Convention::node, 7},
}};

/// The grid as `celldda trace` options, for failure messages.
inline std::string grid_text(Grid grid) {
  std::ostringstream text;
  showValue(grid, text);
  return text.str();
}

}  // namespace celldda::props
