// `celldda hit`: ray hits on points (contract section 13), for rays given as text.
#pragma once

namespace celldda::tool {

/// Runs `hit ...` with the arguments after `hit`; returns the exit status.
int run_hit(int argc, char** argv);

}  // namespace celldda::tool
