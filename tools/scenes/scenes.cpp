#include "celldda_scenes/scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <openvdb/math/Maps.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/tools/LevelSetSphere.h>

namespace celldda::scenes {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a fixed integer recurrence, so that the scenes do not
// depend on a standard library's distributions.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), a multiple of 2^-53 (exact).
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
  /// Uniform in (0, 1], a multiple of 2^-24: a float exactly.
  float density() { return static_cast<float>((next() >> 40) + 1) * 0x1p-24f; }
  /// Uniform integer in [low, high), high - low <= 2^32.
  std::int64_t between(std::int64_t low, std::int64_t high) {
    const auto range = static_cast<std::uint64_t>(high - low);
    return low + static_cast<std::int64_t>(((next() >> 32) * range) >> 32);
  }

 private:
  std::uint64_t state_;
};

bool uniform(const SceneOptions& options) {
  return options.voxel_size[0] == options.voxel_size[1] && options.voxel_size[1] == options.voxel_size[2];
}

int size_of(SceneKind kind, const SceneOptions& options) {
  return options.size == 0 ? default_size(kind) : options.size;
}

}  // namespace

const char* kind_name(SceneKind kind) {
  switch (kind) {
    case SceneKind::sphere_points: return "sphere-points";
    case SceneKind::point_clusters: return "point-clusters";
    case SceneKind::fog: return "fog";
    case SceneKind::near_empty: return "near-empty";
    case SceneKind::level_set_sphere: return "level-set-sphere";
  }
  return "?";
}

bool parse_kind(const std::string& name, SceneKind& kind) {
  for (SceneKind k : all_kinds)
    if (name == kind_name(k)) {
      kind = k;
      return true;
    }
  return false;
}

int default_size(SceneKind kind) {
  switch (kind) {
    case SceneKind::sphere_points: return 32;
    case SceneKind::point_clusters: return 32;
    case SceneKind::fog: return 32;
    case SceneKind::near_empty: return 5;
    case SceneKind::level_set_sphere: return 32;
  }
  return 0;
}

// Bounds that keep each scene within a few seconds and its layout intact (the fog ball stays
// left of the tiles at x = 1024; the near-empty leaves fit 4096 apart in their box).
int max_size(SceneKind kind) {
  switch (kind) {
    case SceneKind::sphere_points: return 1024;
    case SceneKind::point_clusters: return 1024;
    case SceneKind::fog: return 128;
    case SceneKind::near_empty: return 64;
    case SceneKind::level_set_sphere: return 1024;
  }
  return 0;
}

std::string check_options(SceneKind kind, const SceneOptions& options) {
  const int size = size_of(kind, options);
  if (size < 1 || size > max_size(kind))
    return std::string("--size for ") + kind_name(kind) + " takes 1 to " + std::to_string(max_size(kind)) +
           ", not " + std::to_string(options.size);
  for (int a = 0; a < 3; ++a) {
    if (!(std::isfinite(options.voxel_size[a]) && options.voxel_size[a] > 0))
      return "the voxel size must be positive and finite on every axis";
    if (!std::isfinite(options.translation[a])) return "the translation must be finite";
  }
  if (!uniform(options)) {
    if (kind == SceneKind::sphere_points || kind == SceneKind::point_clusters)
      return std::string(kind_name(kind)) +
             " needs a uniform voxel size: OpenVDB's point grids (PointIndexGrid searches) "
             "assume a linear, uniform-scale transform";
    if (kind == SceneKind::level_set_sphere)
      return "level-set-sphere needs a uniform voxel size: a level set's values are distances "
             "in world units";
  }
  return {};
}

openvdb::math::Transform::Ptr scene_transform(const SceneOptions& options) {
  const openvdb::Vec3d scale(options.voxel_size[0], options.voxel_size[1], options.voxel_size[2]);
  const openvdb::Vec3d translation(options.translation[0], options.translation[1], options.translation[2]);
  openvdb::math::MapBase::Ptr map;
  if (uniform(options))
    map = std::make_shared<openvdb::math::UniformScaleTranslateMap>(scale[0], translation);
  else
    map = std::make_shared<openvdb::math::ScaleTranslateMap>(scale, translation);
  return std::make_shared<openvdb::math::Transform>(map);
}

openvdb::points::PointDataGrid::Ptr sphere_shell_points(const SceneOptions& options) {
  const int radius = size_of(SceneKind::sphere_points, options);
  const auto transform = scene_transform(options);
  Random random(options.seed);
  std::vector<openvdb::Vec3d> positions;
  const std::size_t count = std::size_t{8} * static_cast<std::size_t>(radius) * static_cast<std::size_t>(radius);
  positions.reserve(count);
  while (positions.size() < count) {
    // Marsaglia (1972): (u, v) uniform in the unit disc gives a direction uniform on the sphere.
    const double u = 2 * random.unit() - 1, v = 2 * random.unit() - 1;
    const double s = u * u + v * v;
    if (s >= 1 || s == 0) continue;
    const double root = std::sqrt(1 - s);
    const openvdb::Vec3d on_sphere(2 * u * root, 2 * v * root, 1 - 2 * s);
    positions.push_back(transform->indexToWorld(on_sphere * double(radius)));
  }
  const openvdb::points::PointAttributeVector<openvdb::Vec3d> list(positions);
  const auto index = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(list, *transform);
  auto grid = openvdb::points::createPointDataGrid<openvdb::points::NullCodec, openvdb::points::PointDataGrid>(
      *index, list, *transform);
  grid->setName("points");
  return grid;
}

PointClusters random_point_clusters(const SceneOptions& options) {
  const int size = size_of(SceneKind::point_clusters, options);
  constexpr int clusters = 8;
  const auto transform = scene_transform(options);
  Random random(options.seed);
  PointClusters scene;
  const std::size_t per_cluster = std::size_t{16} * static_cast<std::size_t>(size);
  scene.positions.reserve(clusters * per_cluster);
  for (int c = 0; c < clusters; ++c) {
    openvdb::Vec3d centre;
    for (int a = 0; a < 3; ++a) centre[a] = (random.unit() * 8 - 4) * size;
    const double spread = size / 2.0;
    for (std::size_t p = 0; p < per_cluster; ++p) {
      openvdb::Vec3d offset;
      // The sum of three uniforms: a bell of width `spread` around the centre.
      for (int a = 0; a < 3; ++a) offset[a] = (random.unit() + random.unit() + random.unit() - 1.5) * spread;
      scene.positions.push_back(transform->indexToWorld(centre + offset));
    }
  }
  const openvdb::points::PointAttributeVector<openvdb::Vec3d> list(scene.positions);
  scene.index = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(list, *transform);
  scene.index->setName("cluster_index");
  scene.points = openvdb::points::createPointDataGrid<openvdb::points::NullCodec, openvdb::points::PointDataGrid>(
      *scene.index, list, *transform);
  scene.points->setName("cluster_points");
  return scene;
}

openvdb::FloatGrid::Ptr sparse_fog(const SceneOptions& options) {
  const int radius = size_of(SceneKind::fog, options);
  Random random(options.seed);
  auto grid = openvdb::FloatGrid::create(0.0f);
  auto& tree = grid->tree();
  {
    auto accessor = grid->getAccessor();
    const std::int64_t r2 = std::int64_t{radius} * radius;
    for (int i = -radius; i <= radius; ++i)
      for (int j = -radius; j <= radius; ++j)
        for (int k = -radius; k <= radius; ++k) {
          const std::int64_t d2 = std::int64_t{i} * i + std::int64_t{j} * j + std::int64_t{k} * k;
          if (d2 >= r2) continue;
          // Inside half the radius (4 d2 < r2) the density is 1: whole leaves there prune to tiles.
          accessor.setValue(openvdb::Coord(i, j, k), 4 * d2 < r2 ? 1.0f : random.density());
        }
  }
  tree.prune();  // constant active leaves become leaf-level tiles
  tree.addTile(1, openvdb::Coord(1024, 0, 0), 0.5f, true);  // a tile of a lower internal node
  tree.addTile(2, openvdb::Coord(1152, 0, 0), 0.25f, true);  // a tile of an upper internal node
  tree.addTile(2, openvdb::Coord(1280, 0, 0), 0.75f, false);  // inactive: passed over whole
  tree.addTile(3, openvdb::Coord(4096, 0, 0), 0.125f, true);  // a tile of the root's table
  grid->setTransform(scene_transform(options));
  grid->setGridClass(openvdb::GRID_FOG_VOLUME);
  grid->setName("density");
  return grid;
}

openvdb::FloatGrid::Ptr near_empty_leaves(const SceneOptions& options) {
  const int leaves = size_of(SceneKind::near_empty, options);
  constexpr std::int64_t half_extent = std::int64_t{1} << 20;
  constexpr std::int64_t min_apart = 4096;
  Random random(options.seed);
  std::vector<openvdb::Coord> origins;
  while (static_cast<int>(origins.size()) < leaves) {
    openvdb::Coord origin;
    for (int a = 0; a < 3; ++a) {
      std::int64_t x = random.between(-half_extent / 8, half_extent / 8) * 8;
      if (origins.empty()) x = -std::abs(x) - 8;  // the first leaf: negative on every axis
      origin[a] = static_cast<std::int32_t>(x);
    }
    bool apart = true;
    for (const openvdb::Coord& other : origins) {
      std::int64_t farthest = 0;
      for (int a = 0; a < 3; ++a) farthest = std::max<std::int64_t>(farthest, std::abs(std::int64_t{origin[a]} - other[a]));
      apart = apart && farthest >= min_apart;
    }
    if (apart) origins.push_back(origin);
  }
  auto grid = openvdb::FloatGrid::create(0.0f);
  auto accessor = grid->getAccessor();
  for (const openvdb::Coord& origin : origins)
    for (int n = 0; n < 512; ++n) {
      const bool on = n == 0 || (random.next() >> 63) != 0;
      const float value = random.density();
      if (on) accessor.setValue(origin.offsetBy(n >> 6, (n >> 3) & 7, n & 7), value);
    }
  grid->setTransform(scene_transform(options));
  grid->setGridClass(openvdb::GRID_FOG_VOLUME);
  grid->setName("density");
  return grid;
}

openvdb::FloatGrid::Ptr level_set_sphere(const SceneOptions& options) {
  const int radius = size_of(SceneKind::level_set_sphere, options);
  const auto voxel = static_cast<float>(options.voxel_size[0]);
  auto grid = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
      static_cast<float>(radius) * voxel, openvdb::Vec3f(0, 0, 0), voxel, 3.0f, /*threaded=*/false);
  // The sphere is centred on index (0, 0, 0); the transform puts that point at the translation.
  grid->setTransform(scene_transform(options));
  grid->setName("surface");
  return grid;
}

openvdb::GridPtrVec make_scene(SceneKind kind, const SceneOptions& options) {
  const std::string problem = check_options(kind, options);
  if (!problem.empty()) throw std::invalid_argument(problem);
  switch (kind) {
    case SceneKind::sphere_points: return {sphere_shell_points(options)};
    case SceneKind::point_clusters: {
      PointClusters scene = random_point_clusters(options);
      return {scene.index, scene.points};
    }
    case SceneKind::fog: return {sparse_fog(options)};
    case SceneKind::near_empty: return {near_empty_leaves(options)};
    case SceneKind::level_set_sphere: return {level_set_sphere(options)};
  }
  return {};
}

}  // namespace celldda::scenes
