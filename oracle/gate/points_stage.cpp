// The points stage (points_stage.hpp): the point-clusters scene built in memory, three radius
// sets over its PointIndexGrid's points and two over its PointDataGrid's, seeded world rays
// from near one point towards another, every point query against the brute force.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointAttribute.h>
#include <openvdb/points/PointConversion.h>

#include "celldda_openvdb/point_data_hits.hpp"
#include "celldda_openvdb/point_index_hits.hpp"
#include "celldda_scenes/scenes.hpp"
#include "points_stage.hpp"
#include "support/point_data_reference.hpp"
#include "support/point_hits_check.hpp"

namespace celldda::gate {

namespace {

// A cubic voxel (point grids need one) and a translation that are not powers of two.
constexpr double voxel = 0.3;
constexpr std::array<double, 3> translation{0.3, -12.34, 5.7};

// The scene's points as OpenVDB's PointArray.
struct ScenePoints {
  using PosType = openvdb::Vec3R;
  using value_type = openvdb::Vec3R;
  const std::vector<openvdb::Vec3d>& positions;
  std::size_t size() const { return positions.size(); }
  void getPos(std::size_t n, openvdb::Vec3R& xyz) const { xyz = positions[n]; }
};

// Every set goes through both lookups (point_set.hpp), each through both walks, on the same
// rays.
constexpr vdb::PointLookup lookups[] = {vdb::PointLookup::grid_buckets, vdb::PointLookup::ball_lists};
constexpr vdb::PointWalk walks[] = {vdb::PointWalk::tree, vdb::PointWalk::flat};

const char* lookup_name(vdb::PointLookup lookup) {
  return lookup == vdb::PointLookup::ball_lists ? "ball lists" : "grid buckets";
}

const char* walk_name(vdb::PointWalk walk) { return walk == vdb::PointWalk::flat ? "flat" : "tree"; }

struct RadiusSet {
  std::string name;
  double uniform = 0;           // in voxels, when per_point is false
  bool per_point = false;       // radii from the choices below, seeded
};

// Radii in voxels for the per-point set: zero, tiny, inside a cell, reaching neighbours.
constexpr double per_point_choices[6] = {0, 0x1p-30, 0.1, 0.5, 1, 2.5};

std::string hex_ray(const Ray<double>& ray) {
  char text[320];
  std::snprintf(text, sizeof text, "%a %a %a %a %a %a %a %a", ray.origin[0], ray.origin[1],
                ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2], ray.t0, ray.t1);
  return text;
}

// Ray n of a set: from near one point (up to 20 voxels away) towards near another (within 1.5
// voxels), or, one in eight, along an axis through a point's centre.
Ray<double> stage_ray(std::mt19937_64& random, const std::vector<openvdb::Vec3d>& positions) {
  std::uniform_int_distribution<std::size_t> pick(0, positions.size() - 1);
  std::uniform_real_distribution<double> far(-20 * voxel, 20 * voxel), near(-1.5 * voxel, 1.5 * voxel);
  const openvdb::Vec3d& a = positions[pick(random)];
  Ray<double> ray;
  ray.t0 = 0;
  ray.t1 = 2;
  if (random() % 8 == 0) {
    const int axis = static_cast<int>(random() % 3);
    for (int c = 0; c < 3; ++c) ray.origin[c] = a[c];
    ray.origin[axis] -= 20 * voxel;
    ray.direction[axis] = 40 * voxel;
    ray.t1 = 1;
    return ray;
  }
  const openvdb::Vec3d& b = positions[pick(random)];
  for (int c = 0; c < 3; ++c) {
    ray.origin[c] = a[c] + far(random);
    ray.direction[c] = b[c] + near(random) - ray.origin[c];
  }
  if (ray.direction == std::array<double, 3>{0, 0, 0}) ray.direction[0] = voxel;
  return ray;
}

// o.rays seeded rays of one set, each query checked against the brute force over `balls`.
template <class Scene>
void check_rays(const PointsStageOptions& o, std::mt19937_64& random, const std::vector<openvdb::Vec3d>& positions,
                const Scene& scene, const std::vector<oracle::points::Ball>& balls, PointsRow& row,
                PointsStageResult& result) {
  for (std::uint64_t n = 0; n < o.rays; ++n) {
    const Ray<double> ray = stage_ray(random, positions);
    const testing::PointHitsCheck check = testing::check_point_hits(scene, balls, ray);
    ++row.rays;
    row.rays_hit += !check.expected.empty();
    row.hits += check.expected.size();
    if (check.difference.empty()) continue;
    ++row.differences;
    if (result.failures.size() < o.printed)
      result.failures.push_back("points stage: " + row.grid + ", " + row.radii + " ray " + std::to_string(n) +
                                ": " + hex_ray(ray) + "\n  " + check.difference +
                                "\n  reproduce: celldda-gate --point-rays " + std::to_string(n + 1) +
                                " --seed " + std::to_string(o.seed));
  }
}

// One row a walk of one set through one lookup (`set_row` holds the grid, radii and lookup), each
// on the same rays, drawn from `random` as it is on entry (and left as after one walk's).
template <class Spheres>
void check_walks(const PointsStageOptions& o, std::mt19937_64& random,
                 const std::vector<openvdb::Vec3d>& positions, const Spheres& spheres,
                 const std::vector<oracle::points::Ball>& balls, const PointsRow& set_row,
                 PointsStageResult& result) {
  const std::mt19937_64 start = random;
  for (const vdb::PointWalk walk : walks) {
    PointsRow row = set_row;  // its counts start at zero
    row.walk = walk_name(walk);
    const auto scene = spheres.scene(walk);
    row.reach = *std::max_element(scene.reach.begin(), scene.reach.end());
    random = start;
    check_rays(o, random, positions, scene, balls, row, result);
    result.rows.push_back(row);
  }
}

// The same points as the scene's PointDataGrid (its float positions, each point at its exact
// T + s (v + w)): one uniform radius, and per-point radii from a "pscale" attribute. The
// reference reads the grid through OpenVDB (tests/support/point_data_reference.hpp).
void run_point_data_sets(const PointsStageOptions& o, scenes::PointClusters& clusters, PointsStageResult& result) {
  namespace pts = openvdb::points;
  std::mt19937_64 random(o.seed * 0x9E3779B97F4A7C15ull + 3);
  std::vector<float> pscale;
  for (std::size_t n = 0; n < clusters.positions.size(); ++n)
    pscale.push_back(static_cast<float>(per_point_choices[random() % 6] * voxel));
  pts::appendAttribute<float>(clusters.points->tree(), "pscale");
  pts::populateAttribute(clusters.points->tree(), clusters.index->tree(), "pscale",
                         pts::PointAttributeVector<float>(pscale));
  const std::vector<RadiusSet> sets{{"uniform 0.5 voxel", 0.5, false}, {"pscale, 0 to 2.5 voxels", 0, true}};
  for (const RadiusSet& set : sets) {
    const vdb::PointDataRadii radii{set.uniform * voxel, set.per_point ? "pscale" : ""};
    const std::vector<oracle::points::Ball> balls =
        testing::point_data_reference_balls(*clusters.points, radii.uniform, radii.attribute);
    const std::mt19937_64 set_random = random;  // the same rays through both lookups
    for (const vdb::PointLookup lookup : lookups) {
      const vdb::PointDataSpheres spheres(*clusters.points, radii, lookup);
      if (spheres.error() != vdb::PointSetError::none) {
        result.setup_error = "PointDataGrid, " + set.name + ": " + vdb::describe(spheres.error());
        return;
      }
      PointsRow row;
      row.grid = "PointDataGrid";
      row.radii = set.name;
      row.lookup = lookup_name(lookup);
      row.points = spheres.point_count();
      random = set_random;
      check_walks(o, random, clusters.positions, spheres, balls, row, result);
    }
  }
}

}  // namespace

PointsStageResult run_points_stage(const PointsStageOptions& o) {
  PointsStageResult result;
  result.built = true;
  const auto start = std::chrono::steady_clock::now();
  openvdb::initialize();
  scenes::SceneOptions options;  // the kind's default size and seed
  options.voxel_size = {voxel, voxel, voxel};
  options.translation = translation;
  scenes::PointClusters clusters;
  try {
    clusters = scenes::random_point_clusters(options);
  } catch (const std::exception& e) {
    result.setup_error = std::string("point-clusters: ") + e.what();
    return result;
  }
  const ScenePoints points{clusters.positions};
  const std::vector<RadiusSet> sets{
      {"uniform 0.5 voxel", 0.5, false}, {"uniform 1.7 voxels", 1.7, false}, {"per point, 0 to 2.5 voxels", 0, true}};
  for (std::size_t s = 0; s < sets.size() && result.setup_error.empty(); ++s) {
    std::mt19937_64 random(o.seed * 0x9E3779B97F4A7C15ull + s);
    std::vector<double> radii;
    if (sets[s].per_point)
      for (std::size_t n = 0; n < points.size(); ++n) radii.push_back(per_point_choices[random() % 6] * voxel);
    const vdb::PointRadii radius_source{sets[s].uniform * voxel, sets[s].per_point ? &radii : nullptr};
    const std::mt19937_64 set_random = random;  // the same rays through both lookups
    for (const vdb::PointLookup lookup : lookups) {
      const vdb::PointIndexSpheres<ScenePoints> spheres(*clusters.index, points, radius_source, lookup);
      if (spheres.error() != vdb::PointSetError::none) {
        result.setup_error = sets[s].name + ": " + vdb::describe(spheres.error());
        break;
      }
      std::vector<points::Sphere> balls;
      for (std::uint64_t n = 0; n < points.size(); ++n) balls.push_back(spheres.ball(n));
      PointsRow row;
      row.grid = "PointIndexGrid";
      row.radii = sets[s].name;
      row.lookup = lookup_name(lookup);
      row.points = points.size();
      random = set_random;
      check_walks(o, random, clusters.positions, spheres, testing::reference_balls(balls), row, result);
    }
  }
  if (result.setup_error.empty()) run_point_data_sets(o, clusters, result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace celldda::gate
