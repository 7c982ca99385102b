// The gate's points stage: the library's point queries (celldda/points/point_hits.hpp: first
// hit, every hit in order, any hit) on the built-in point-clusters scene (tools/scenes, default
// size and seed): its PointIndexGrid with its points (celldda_openvdb/point_index_hits.hpp) and
// its PointDataGrid (point_data_hits.hpp), in world space through a transform whose voxel size
// and translation are not powers of two, for uniform and per-point radii, each ray compared
// with the brute force over every point (tests/support/point_hits_check.hpp, CGAL's CORE::Expr).
// This header is free of OpenVDB: points_stage.cpp is built with the tree stage
// (CELLDDA_HAVE_TREE_STAGE); without it the stage reports itself as not built.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace celldda::gate {

/// What the points stage runs.
struct PointsStageOptions {
  std::uint64_t rays = 5000;  ///< rays per radius set (0: the stage is off)
  std::uint64_t seed = 0;     ///< ray n of a radius set depends on (seed, set, n) only
  std::size_t printed = 10;   ///< differences printed in full
};

/// One radius set's counts.
struct PointsRow {
  std::string grid;              ///< PointIndexGrid (with the point array) or PointDataGrid
  std::string radii;             ///< how the balls' radii were chosen
  std::string lookup;            ///< "grid buckets" or "ball lists" (vdb::PointLookup)
  std::string walk;              ///< "tree" or "flat" (vdb::PointWalk)
  std::uint64_t points = 0;      ///< balls in the set
  std::uint64_t rays = 0;
  std::uint64_t rays_hit = 0;    ///< rays the brute force finds some hit for
  std::uint64_t hits = 0;        ///< hits, all rays together
  std::uint64_t differences = 0; ///< rays on which some query differs from the brute force
  std::int64_t reach = 0;        ///< the walk's reach (cells, largest axis; 0 for ball lists)
};

/// What the stage found.
struct PointsStageResult {
  bool built = false;       ///< false: this build has no OpenVDB, and nothing ran
  std::string setup_error;  ///< a scene or set that could not be built
  std::vector<PointsRow> rows;
  std::vector<std::string> failures;  ///< the first `printed` differences: ray in %a, what differs
  double seconds = 0;

  bool passed() const;
};

/// Runs the stage.
PointsStageResult run_points_stage(const PointsStageOptions& options);

/// The stage's table and verdict as text, and its section of the Markdown summary.
std::string points_stage_text(const PointsStageResult& result);
std::string points_stage_markdown(const PointsStageResult& result);
/// The stage as a JSON object.
std::string points_stage_json(const PointsStageResult& result);

}  // namespace celldda::gate
