// `celldda scene`: writes a deterministic test scene (tools/scenes/) to a .vdb or .nvdb file.
#pragma once

namespace celldda::tool {

/// Runs `scene` with the arguments after the subcommand name; returns the exit status.
int run_scene(int argc, char** argv);

/// The text of `celldda scene --help`.
extern const char* const scene_usage;

}  // namespace celldda::tool
