// `celldda render` (without --slice): a point scene drawn three ways side by side, each pixel a
// ray, each method's hits from its real traversal, as a PNG.
#pragma once

namespace celldda::tool {

/// Runs `render ...` (no --slice) with the arguments after `render`; returns the exit status.
int run_render_points(int argc, char** argv);

}  // namespace celldda::tool
