// `celldda render --slice`: one plane of index space, a ray in it, and the cells that celldda,
// a node DDA and the seed's +1/2 recipe visit, each drawn from its real traversal, as a PNG.
#pragma once

namespace celldda::tool {

/// True when the arguments after `render` hold --slice (before any "--").
bool asks_for_slice(int argc, char** argv);

/// Runs `render --slice` with the arguments after `render`; returns the exit status.
int run_render_slice(int argc, char** argv);

/// The text of `celldda render --slice --help`.
extern const char* const render_slice_usage;

}  // namespace celldda::tool
