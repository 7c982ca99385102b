// The gate's tree stage: every tree query of the library (celldda/tree, celldda/world) on the
// built-in scenes (tools/scenes), through both adapters (OpenVDB's view and the NanoVDB grid
// nanovdb::openToNanoVDB makes), both conventions, both precisions, in index space and in world
// space, compared with the oracle's brute force (oracle/trees). This header is free of OpenVDB:
// the stage's OpenVDB-heavy code is in tree_stage*.cpp, built only when OpenVDB and NanoVDB are
// found (CELLDDA_HAVE_TREE_STAGE); the summaries are in tree_stage_summary.cpp.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "celldda/ray.hpp"

namespace celldda::gate {

/// What the tree stage runs.
struct TreeStageOptions {
  std::uint64_t rays = 2000;       ///< rays per scene grid and space (0: the stage is off)
  std::uint64_t seed = 0;          ///< ray n of a grid and space depends on (seed, grid, space, n) only
  unsigned threads = 1;
  std::vector<std::string> kinds;  ///< scene kinds to build (celldda scene's names); empty: all
  std::string corrupt;             ///< a query name: its answers are nudged before comparing (tests)
  std::size_t printed = 10;        ///< differences printed in full
};

/// The queries the stage compares, by the names its rows and --tree-corrupt use.
const std::vector<std::string>& tree_stage_queries();

/// One row of the stage's summary.
struct TreeRowKey {
  std::string grid;   ///< "kind/grid name"
  std::string query;  ///< one of tree_stage_queries()
  Convention convention = Convention::cell;
  bool single = false;  ///< float rays (else double)
  bool world = false;   ///< world-space rays through the grid's transform (else index space)
  bool operator<(const TreeRowKey& o) const {
    return std::tie(grid, query, convention, single, world) <
           std::tie(o.grid, o.query, o.convention, o.single, o.world);
  }
};

/// What a row counts: every ray goes through both adapters.
struct TreeRowCounts {
  std::uint64_t rays = 0;          ///< rays compared
  std::uint64_t nonempty = 0;      ///< of them, rays whose brute-force answer holds something
  std::uint64_t differences = 0;   ///< rays on which either adapter differs from the brute force
  std::uint64_t openvdb = 0;       ///< of them, through the OpenVDB adapter
  std::uint64_t nanovdb = 0;       ///< through the NanoVDB adapter
  std::uint64_t not_compared = 0;  ///< nodes: rays whose node lists are too long to derive
  TreeRowCounts& operator+=(const TreeRowCounts& o);
};

/// One difference, as printed: the ray in %a and both answers from the first difference.
struct TreeFailure {
  std::string grid;
  std::uint64_t ray = 0;  ///< its number in its grid and space
  std::string text;
};

/// The stage's outcome.
struct TreeStageResult {
  bool built = false;       ///< false: celldda-gate was built without the stage; nothing checked
  std::string setup_error;  ///< a scene or map that could not be made: the stage fails
  std::vector<std::string> scenes;  ///< one line per grid checked: kind, type, transform, targets
  std::map<TreeRowKey, TreeRowCounts> rows;
  std::vector<TreeFailure> failures;  ///< up to `printed` differences, in ray order per grid
  double seconds = 0;

  std::uint64_t rays() const;         ///< over all rows
  std::uint64_t differences() const;  ///< over all rows
  /// Passed: built, set up, some rays compared and no difference.
  bool passed() const { return built && setup_error.empty() && rays() > 0 && differences() == 0; }
};

/// Runs the stage (when built; otherwise says so in `built`).
TreeStageResult run_tree_stage(const TreeStageOptions& options);

/// The stage's table as text (stdout), Markdown (a section of gate-summary.md) and a JSON
/// value (gate-summary.json's "tree_stage"); `options` as it ran.
std::string tree_stage_text(const TreeStageResult& result, const TreeStageOptions& options);
std::string tree_stage_markdown(const TreeStageResult& result, const TreeStageOptions& options);
std::string tree_stage_json(const TreeStageResult& result, const TreeStageOptions& options);

}  // namespace celldda::gate
