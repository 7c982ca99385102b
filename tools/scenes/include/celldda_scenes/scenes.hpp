// Deterministic test scenes as OpenVDB grids, built in memory: one function per kind, so that
// `celldda scene`, the gate and the benchmarks build the same grids from the same options.
// Every random choice comes from SceneOptions::seed (SplitMix64, integer arithmetic and
// correctly rounded IEEE operations only), never from the clock: the same options give the
// same grids on every run and every machine with the same OpenVDB.
//
// The scenes are laid out in index space (what the tree holds does not depend on the
// transform); the grid's transform then maps index space to world space: voxel size s (per
// axis) and translation T, world = T + s * index.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

namespace celldda::scenes {

/// The scene kinds.
enum class SceneKind {
  sphere_points,     ///< points on a sphere shell of radius `size` voxels (PointDataGrid)
  point_clusters,    ///< 8 seeded clusters of 16 * size points (PointIndexGrid + PointDataGrid)
  fog,               ///< a fog ball of radius `size` and active tiles at every level (FloatGrid)
  near_empty,        ///< `size` leaves thousands of voxels apart, negative coordinates too
  level_set_sphere,  ///< tools::createLevelSetSphere of radius `size` voxels (FloatGrid)
};

/// Every kind, in the order `celldda scene --help` lists them.
inline constexpr std::array<SceneKind, 5> all_kinds = {
    SceneKind::sphere_points, SceneKind::point_clusters, SceneKind::fog, SceneKind::near_empty,
    SceneKind::level_set_sphere};

/// The kind's command-line name ("sphere-points", "point-clusters", "fog", "near-empty",
/// "level-set-sphere").
const char* kind_name(SceneKind kind);
/// Reads a kind's name; false when it names none.
bool parse_kind(const std::string& name, SceneKind& kind);
/// The size a kind takes when none is given, and the largest it accepts.
int default_size(SceneKind kind);
int max_size(SceneKind kind);

/// What a scene is built from.
struct SceneOptions {
  int size = 0;                                   ///< the kind's scale (see SceneKind); 0: its default
  std::uint64_t seed = 1;                         ///< every random choice derives from it
  std::array<double, 3> voxel_size{1.0, 1.0, 1.0};  ///< world size of a voxel per axis, > 0
  std::array<double, 3> translation{0.0, 0.0, 0.0};  ///< world position of index (0, 0, 0)
};

/// Why the options cannot make this kind of scene (an empty string when they can): a size
/// out of range, a voxel size that is not positive and finite, a translation that is not
/// finite, or an anisotropic voxel size for a kind that needs cubic voxels (point grids:
/// OpenVDB's PointIndexGrid searches assume a "linear, uniform-scale transform"; level sets:
/// their values are distances in world units).
std::string check_options(SceneKind kind, const SceneOptions& options);

/// The grid's transform: a UniformScaleTranslateMap for cubic voxels, a ScaleTranslateMap
/// otherwise.
openvdb::math::Transform::Ptr scene_transform(const SceneOptions& options);

/// Points on the sphere of radius `size` voxels around index (0, 0, 0), 8 * size^2 of them,
/// directions uniform on the sphere (Marsaglia's method). Grid name "points".
openvdb::points::PointDataGrid::Ptr sphere_shell_points(const SceneOptions& options);

/// Random point clusters: the points (world space, in generation order), their PointIndexGrid
/// (its leaves hold indices into `positions`), and a PointDataGrid made from that index grid
/// holding the same points (same topology). Grid names "cluster_index", "cluster_points".
struct PointClusters {
  std::vector<openvdb::Vec3d> positions;
  openvdb::tools::PointIndexGrid::Ptr index;
  openvdb::points::PointDataGrid::Ptr points;
};
PointClusters random_point_clusters(const SceneOptions& options);

/// A fog volume: a ball of radius `size` voxels around index (0, 0, 0), density 1 inside half
/// the radius (pruned into leaf-level tiles) and seeded random values in (0, 1] outside it;
/// and on the +x axis (y, z in [0, 8)) an active leaf-sized tile at x = 1024, an active
/// 128-voxel internal-node tile at x = 1152, an inactive one at x = 1280, and an active
/// root-level 4096-voxel tile at x = 4096. Grid name "density", class fog volume.
openvdb::FloatGrid::Ptr sparse_fog(const SceneOptions& options);

/// `size` leaves at seeded leaf-aligned origins in [-2^20, 2^20)^3, every two at least 4096
/// voxels apart on some axis, the first at negative coordinates on every axis; each with a
/// seeded half of its voxels active (its first voxel always), values in (0, 1]. Grid name
/// "density".
openvdb::FloatGrid::Ptr near_empty_leaves(const SceneOptions& options);

/// tools::createLevelSetSphere with radius `size` voxels around index (0, 0, 0), half width 3
/// voxels, distances in world units of the (uniform) voxel size. Grid name "surface". Uses
/// no random choice.
openvdb::FloatGrid::Ptr level_set_sphere(const SceneOptions& options);

/// The grids of a scene, in the order they are written. Throws std::invalid_argument with
/// check_options' message when the options cannot make this kind.
openvdb::GridPtrVec make_scene(SceneKind kind, const SceneOptions& options);

}  // namespace celldda::scenes
