// celldda-bench-points: ray hits on point sets (issue 9), each point a ball of radius 1/2
// voxel, N = 10^4 to 10^7 points uniform in a cube of 8 N voxels (voxel size 1), rays from
// outside aimed at random points. Named as celldda-bench's benchmarks:
//   hit-first/<implementation>/cell/<precision>/points-<N>   counter rays_per_s
//   hit-any/<implementation>/cell/<precision>/points-<N>
// Implementations:
//   celldda        celldda's exact first_hit and any_hit on a PointIndexGrid
//                  (celldda_openvdb/point_index_hits.hpp), its automatic lookup (the ball
//                  lists for these radii) and its automatic walk (flat: these scenes' boxes
//                  are full of leaves);
//   celldda-tree-walk  the same lists through the tree's hierarchy (PointWalk::tree): what
//                  the flat walk gains;
//   celldda-grid-buckets  the same through the grid's own buckets and the grown walk
//                  (PointLookup::grid_buckets, automatic walk): what the ball lists gain;
//   openvdb-recipe the seed's recipe built from OpenVDB parts as a user would: math::DDA on
//                  the origin + (1/2, 1/2, 1/2) after Ray::clip to the grid's box, each voxel's
//                  points through a ValueAccessor and getIndices, a double quadratic sphere test,
//                  stopping at the first voxel with a hit;
//   embree         Embree 3's RTC_GEOMETRY_TYPE_SPHERE_POINT (float), one thread, its BVH built
//                  once before timing (the build time is reported beside);
//   brute-force    every ball by celldda's exact test (10^4 points, the first 500 rays);
// and on a PointDataGrid of the same positions (float offsets, OpenVDB's default codec):
//   celldda-pointdata        celldda's first_hit and any_hit (celldda_openvdb/point_data_hits.hpp),
//                            each point at its exact position T + s (v + w);
//   openvdb-recipe-pointdata the recipe as above, each voxel's points through an
//                            AttributeHandle<Vec3f>, the position ijk + w in double.
// After the timings, a table: per scene and implementation, rays with a hit, and against the
// reference (celldda's first hit on the same grid kind, itself checked against the brute force
// on 10^4 points for the PointIndexGrid) the rays missed, the hits where there is none, the
// wrong first hits, and bytes per point. Flags besides Google Benchmark's: --seed=N (printed),
// --quick (10^4 and 10^5 points, fewer rays).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <openvdb/math/DDA.h>
#include <openvdb/math/Ray.h>
#include <openvdb/openvdb.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/points/point_hits.hpp"
#include "celldda_openvdb/point_data_hits.hpp"
#include "celldda_openvdb/point_index_hits.hpp"
#include "points_embree.hpp"

namespace celldda::bench {
namespace {

constexpr double radius = 0.5;

// OpenVDB's PointArray over the scene's positions.
struct PointList {
  using PosType = openvdb::Vec3R;
  using value_type = openvdb::Vec3R;
  const std::vector<std::array<double, 3>>* positions = nullptr;
  std::size_t size() const { return positions->size(); }
  void getPos(std::size_t n, openvdb::Vec3R& xyz) const {
    const std::array<double, 3>& p = (*positions)[n];
    xyz = openvdb::Vec3R(p[0], p[1], p[2]);
  }
};

struct PointScene {
  std::string name;
  std::vector<std::array<double, 3>> positions;
  std::vector<double> radii;
  PointList list;
  openvdb::tools::PointIndexGrid::Ptr grid;
  std::unique_ptr<vdb::PointIndexSpheres<PointList>> spheres;
  std::unique_ptr<vdb::PointIndexSpheres<PointList>> bucket_spheres;  // PointLookup::grid_buckets
  double bucket_setup_seconds = 0;
  openvdb::points::PointDataGrid::Ptr data_grid;  // the same positions, OpenVDB's float offsets
  std::unique_ptr<vdb::PointDataSpheres> data_spheres;
  double data_setup_seconds = 0;
  std::map<const void*, std::uint64_t> leaf_first_id;  // the recipe's ids: each leaf's first point
  std::unique_ptr<EmbreeSpheres> embree;
  std::vector<Ray<double>> rays;
  double celldda_setup_seconds = 0;
  openvdb::BBoxd recipe_bounds;  // the voxels' node boxes after the +1/2 offset: [i, i + 1)
};

std::unique_ptr<PointScene> make_scene(std::size_t count, std::size_t ray_count, std::uint64_t seed) {
  auto scene = std::make_unique<PointScene>();
  scene->name = "points-1e" + std::to_string(static_cast<int>(std::lround(std::log10(static_cast<double>(count)))));
  std::mt19937_64 random(seed + count);
  const double side = std::cbrt(8.0 * static_cast<double>(count));
  std::uniform_real_distribution<double> inside(0, side), unit(-1, 1);
  for (std::size_t n = 0; n < count; ++n) scene->positions.push_back({inside(random), inside(random), inside(random)});
  scene->radii.assign(count, radius);
  scene->list.positions = &scene->positions;
  const auto transform = openvdb::math::Transform::createLinearTransform(1.0);
  scene->grid = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(scene->list, *transform);
  const auto start = std::chrono::steady_clock::now();
  scene->spheres = std::make_unique<vdb::PointIndexSpheres<PointList>>(*scene->grid, scene->list, vdb::PointRadii{radius});
  scene->celldda_setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto bucket_start = std::chrono::steady_clock::now();
  scene->bucket_spheres = std::make_unique<vdb::PointIndexSpheres<PointList>>(
      *scene->grid, scene->list, vdb::PointRadii{radius}, vdb::PointLookup::grid_buckets);
  scene->bucket_setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - bucket_start).count();
  scene->data_grid = openvdb::points::createPointDataGrid<openvdb::points::NullCodec, openvdb::points::PointDataGrid>(
      *scene->grid, scene->list, *transform);
  std::uint64_t first_id = 0;
  for (auto leaf = scene->data_grid->tree().cbeginLeaf(); leaf; ++leaf) {
    scene->leaf_first_id[&*leaf] = first_id;
    first_id += leaf->pointCount();
  }
  const auto data_start = std::chrono::steady_clock::now();
  scene->data_spheres = std::make_unique<vdb::PointDataSpheres>(*scene->data_grid, vdb::PointDataRadii{radius, ""});
  scene->data_setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - data_start).count();
  if (scene->spheres->error() != vdb::PointSetError::none || scene->bucket_spheres->error() != vdb::PointSetError::none ||
      scene->data_spheres->error() != vdb::PointSetError::none) {
    std::fprintf(stderr, "%s: celldda refused the scene\n", scene->name.c_str());
    std::exit(2);
  }
  scene->embree = std::make_unique<EmbreeSpheres>(scene->positions, scene->radii);
  const openvdb::CoordBBox box = scene->grid->evalActiveVoxelBoundingBox();  // once, as a user would
  scene->recipe_bounds = openvdb::BBoxd(box.min().asVec3d(), box.max().asVec3d() + openvdb::Vec3d(1, 1, 1));
  // Rays from a sphere around the cube towards a random point, within a voxel.
  const double centre = side / 2;
  for (std::size_t r = 0; r < ray_count; ++r) {
    std::array<double, 3> v{};
    double length2 = 0;
    do {
      for (double& x : v) x = unit(random);
      length2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    } while (length2 > 1 || length2 < 1e-6);
    const double scale = side / std::sqrt(length2);
    const std::array<double, 3>& target = scene->positions[random() % count];
    Ray<double> ray;
    for (int a = 0; a < 3; ++a) {
      ray.origin[a] = centre + v[a] * scale;
      ray.direction[a] = target[a] + unit(random) - ray.origin[a];
    }
    ray.t0 = 0;
    ray.t1 = 2;
    scene->rays.push_back(ray);
  }
  return scene;
}

// The recipe's sphere test, the double quadratic a user writes: the entry time in [t0, t1]
// (t0 when the ray starts inside), or none. a = d . d.
std::optional<double> recipe_entry(const openvdb::Vec3d& origin, const openvdb::Vec3d& direction, double a,
                                   const openvdb::Vec3d& centre, const Ray<double>& ray) {
  const openvdb::Vec3d oc = origin - centre;
  const double b = oc.dot(direction), cc = oc.dot(oc) - radius * radius;
  const double disc = b * b - a * cc;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  double t = (-b - s) / a;
  if (t < ray.t0 && (-b + s) / a >= ray.t0) t = ray.t0;  // the ray starts inside
  if (t < ray.t0 || t > ray.t1) return std::nullopt;
  return t;
}

// The recipe's walk (see the header comment): math::DDA on the origin + (1/2, 1/2, 1/2) after
// Ray::clip, each voxel handed to nearest(ijk, origin, direction, d . d), which returns the
// voxel's nearest hit or -1; the first voxel with a hit ends it.
template <class Nearest>
std::int64_t recipe_walk(const PointScene& scene, const Ray<double>& ray, Nearest&& nearest) {
  using RayT = openvdb::math::Ray<double>;
  const openvdb::Vec3d offset(0.5, 0.5, 0.5);
  const openvdb::Vec3d origin(ray.origin[0], ray.origin[1], ray.origin[2]);
  const openvdb::Vec3d direction(ray.direction[0], ray.direction[1], ray.direction[2]);
  RayT shifted(origin + offset, direction, ray.t0, ray.t1);
  if (!shifted.clip(scene.recipe_bounds)) return -1;
  openvdb::math::DDA<RayT, 0> dda(shifted);
  const double a = direction.dot(direction);
  do {
    const std::int64_t best = nearest(dda.voxel(), origin, direction, a);
    if (best >= 0) return best;
  } while (dda.step());
  return -1;
}

// The recipe on the PointIndexGrid: each voxel's points through a ValueAccessor and getIndices.
// The hit's index, or -1.
std::int64_t recipe_first_hit(const PointScene& scene, const Ray<double>& ray) {
  openvdb::tree::ValueAccessor<const openvdb::tools::PointIndexTree> accessor(scene.grid->tree());
  return recipe_walk(scene, ray, [&](const openvdb::Coord& ijk, const openvdb::Vec3d& origin,
                                     const openvdb::Vec3d& direction, double a) {
    const auto* leaf = accessor.probeConstLeaf(ijk);
    const openvdb::PointIndex32 *begin = nullptr, *end = nullptr;
    std::int64_t best = -1;
    if (leaf == nullptr || !leaf->getIndices(ijk, begin, end)) return best;
    double best_t = 0;
    for (const auto* index = begin; index != end; ++index) {
      const std::array<double, 3>& c = scene.positions[static_cast<std::uint32_t>(*index)];
      const std::optional<double> t = recipe_entry(origin, direction, a, openvdb::Vec3d(c[0], c[1], c[2]), ray);
      if (t && (best < 0 || *t < best_t)) {
        best = static_cast<std::uint32_t>(*index);
        best_t = *t;
      }
    }
    return best;
  });
}

// The recipe on the PointDataGrid: each voxel's points through an AttributeHandle bound to its
// leaf (as OpenVDB's examples read positions), the position ijk + w in double; the hit's index
// in the grid's order, or -1.
std::int64_t recipe_pointdata_first_hit(const PointScene& scene, const Ray<double>& ray) {
  using Leaf = openvdb::points::PointDataTree::LeafNodeType;
  openvdb::tree::ValueAccessor<const openvdb::points::PointDataTree> accessor(scene.data_grid->tree());
  const Leaf* bound = nullptr;
  std::optional<openvdb::points::AttributeHandle<openvdb::Vec3f>> positions;
  return recipe_walk(scene, ray, [&](const openvdb::Coord& ijk, const openvdb::Vec3d& origin,
                                     const openvdb::Vec3d& direction, double a) {
    std::int64_t best = -1;
    const Leaf* leaf = accessor.probeConstLeaf(ijk);
    if (leaf == nullptr) return best;
    const openvdb::Index voxel = Leaf::coordToOffset(ijk);
    const openvdb::Index end = static_cast<openvdb::Index>(leaf->getValue(voxel));
    const openvdb::Index begin = voxel == 0 ? 0 : static_cast<openvdb::Index>(leaf->getValue(voxel - 1));
    if (begin == end) return best;
    if (leaf != bound) {
      bound = leaf;
      positions.emplace(leaf->constAttributeArray("P"));
    }
    double best_t = 0;
    for (openvdb::Index i = begin; i < end; ++i) {
      const openvdb::Vec3d c = ijk.asVec3d() + openvdb::Vec3d(positions->get(i));
      const std::optional<double> t = recipe_entry(origin, direction, a, c, ray);
      if (t && (best < 0 || *t < best_t)) {
        best = static_cast<std::int64_t>(scene.leaf_first_id.at(leaf) + i);
        best_t = *t;
      }
    }
    return best;
  });
}

std::int64_t brute_first_hit(const PointScene& scene, const Ray<double>& ray) {
  std::int64_t best = -1;
  points::SphereEntry best_entry;
  points::Sphere best_ball;
  for (std::size_t n = 0; n < scene.positions.size(); ++n) {
    const points::Sphere ball{scene.positions[n], radius};
    const points::SphereEntry e = points::sphere_entry(ray, ball);
    if (e.hit && (best < 0 || points::compare_entries(ray, ball, e, best_ball, best_entry) < 0)) {
      best = static_cast<std::int64_t>(n);
      best_entry = e;
      best_ball = ball;
    }
  }
  return best;
}

std::int64_t celldda_first_hit(const PointScene& scene, const Ray<double>& ray) {
  const std::optional<points::PointHit> hit = points::first_hit(scene.spheres->scene(), ray);
  return hit ? static_cast<std::int64_t>(hit->id) : -1;
}

bool celldda_any_hit(const PointScene& scene, const Ray<double>& ray) {
  return points::any_hit(scene.spheres->scene(), ray).has_value();
}

std::int64_t celldda_tree_walk_first_hit(const PointScene& scene, const Ray<double>& ray) {
  const std::optional<points::PointHit> hit = points::first_hit(scene.spheres->scene(vdb::PointWalk::tree), ray);
  return hit ? static_cast<std::int64_t>(hit->id) : -1;
}

bool celldda_tree_walk_any_hit(const PointScene& scene, const Ray<double>& ray) {
  return points::any_hit(scene.spheres->scene(vdb::PointWalk::tree), ray).has_value();
}

std::int64_t celldda_buckets_first_hit(const PointScene& scene, const Ray<double>& ray) {
  const std::optional<points::PointHit> hit = points::first_hit(scene.bucket_spheres->scene(), ray);
  return hit ? static_cast<std::int64_t>(hit->id) : -1;
}

bool celldda_buckets_any_hit(const PointScene& scene, const Ray<double>& ray) {
  return points::any_hit(scene.bucket_spheres->scene(), ray).has_value();
}

std::int64_t celldda_pointdata_first_hit(const PointScene& scene, const Ray<double>& ray) {
  const std::optional<points::PointHit> hit = points::first_hit(scene.data_spheres->scene(), ray);
  return hit ? static_cast<std::int64_t>(hit->id) : -1;
}

bool celldda_pointdata_any_hit(const PointScene& scene, const Ray<double>& ray) {
  return points::any_hit(scene.data_spheres->scene(), ray).has_value();
}

using FirstHit = std::int64_t (*)(const PointScene&, const Ray<double>&);
using AnyHit = bool (*)(const PointScene&, const Ray<double>&);

std::int64_t embree_first_hit(const PointScene& scene, const Ray<double>& ray) { return scene.embree->first_hit(ray); }
bool embree_any_hit(const PointScene& scene, const Ray<double>& ray) { return scene.embree->any_hit(ray); }
bool recipe_any_hit(const PointScene& scene, const Ray<double>& ray) { return recipe_first_hit(scene, ray) >= 0; }
bool recipe_pointdata_any_hit(const PointScene& scene, const Ray<double>& ray) {
  return recipe_pointdata_first_hit(scene, ray) >= 0;
}

struct Method {
  const char* name;
  const char* precision;
  FirstHit first;
  AnyHit any;
  bool small_scenes_only;
  bool on_point_data;  // ids in the PointDataGrid's order, checked against celldda-pointdata
};

const Method methods[] = {
    {"celldda", "double", celldda_first_hit, celldda_any_hit, false, false},
    {"celldda-tree-walk", "double", celldda_tree_walk_first_hit, celldda_tree_walk_any_hit, false, false},
    {"celldda-grid-buckets", "double", celldda_buckets_first_hit, celldda_buckets_any_hit, false, false},
    {"openvdb-recipe", "double", recipe_first_hit, recipe_any_hit, false, false},
    {"embree", "float", embree_first_hit, embree_any_hit, false, false},
    {"brute-force", "double", brute_first_hit, nullptr, true, false},
    {"celldda-pointdata", "double", celldda_pointdata_first_hit, celldda_pointdata_any_hit, false, true},
    {"openvdb-recipe-pointdata", "double", recipe_pointdata_first_hit, recipe_pointdata_any_hit, false, true},
};

std::size_t rays_for(const Method& m, const PointScene& scene) {
  return m.small_scenes_only ? std::min<std::size_t>(500, scene.rays.size()) : scene.rays.size();
}

void register_benchmarks(const std::vector<std::unique_ptr<PointScene>>& scenes) {
  for (const auto& scene_ptr : scenes) {
    const PointScene* scene = scene_ptr.get();
    for (const Method& m : methods) {
      if (m.small_scenes_only && scene->positions.size() > 10000) continue;
      const Method* method = &m;
      const std::size_t count = rays_for(m, *scene);
      const std::string suffix = std::string("/") + m.name + "/cell/" + m.precision + "/" + scene->name;
      benchmark::RegisterBenchmark(("hit-first" + suffix).c_str(), [=](benchmark::State& state) {
        std::int64_t sum = 0;
        for (auto _ : state)
          for (std::size_t r = 0; r < count; ++r) sum += method->first(*scene, scene->rays[r]);
        benchmark::DoNotOptimize(sum);
        state.counters["rays_per_s"] =
            benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate);
      });
      if (m.any == nullptr) continue;
      benchmark::RegisterBenchmark(("hit-any" + suffix).c_str(), [=](benchmark::State& state) {
        std::int64_t sum = 0;
        for (auto _ : state)
          for (std::size_t r = 0; r < count; ++r) sum += method->any(*scene, scene->rays[r]);
        benchmark::DoNotOptimize(sum);
        state.counters["rays_per_s"] =
            benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate);
      });
    }
  }
}

// The answers table: every method's first and any hits against the reference.
void print_answers(const std::vector<std::unique_ptr<PointScene>>& scenes) {
  std::printf("\n| scene | implementation | rays | with a hit | missed | hit where none | wrong first | any: missed | any: hit where none | bytes per point | set-up s |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& scene : scenes) {
    const std::size_t points = scene->positions.size();
    std::vector<std::int64_t> index_reference, data_reference;
    for (const Ray<double>& ray : scene->rays) {
      index_reference.push_back(celldda_first_hit(*scene, ray));
      data_reference.push_back(celldda_pointdata_first_hit(*scene, ray));
    }
    for (const Method& m : methods) {
      if (m.small_scenes_only && points > 10000) continue;
      const std::vector<std::int64_t>& reference = m.on_point_data ? data_reference : index_reference;
      const std::size_t count = rays_for(m, *scene);
      std::uint64_t with_hit = 0, missed = 0, spurious = 0, wrong = 0, any_missed = 0, any_spurious = 0;
      for (std::size_t r = 0; r < count; ++r) {
        const std::int64_t got = m.first(*scene, scene->rays[r]);
        with_hit += got >= 0;
        if (reference[r] >= 0 && got < 0) ++missed;
        if (reference[r] < 0 && got >= 0) ++spurious;
        if (reference[r] >= 0 && got >= 0 && got != reference[r]) ++wrong;
        if (m.any != nullptr) {
          const bool any = m.any(*scene, scene->rays[r]);
          any_missed += reference[r] >= 0 && !any;
          any_spurious += reference[r] < 0 && any;
        }
      }
      double bytes = 0, setup = 0;
      if (std::strcmp(m.name, "celldda") == 0 || std::strcmp(m.name, "celldda-tree-walk") == 0) {
        bytes = static_cast<double>(scene->grid->memUsage() + scene->spheres->index_bytes());
        setup = scene->celldda_setup_seconds;
      } else if (std::strcmp(m.name, "celldda-grid-buckets") == 0) {
        bytes = static_cast<double>(scene->grid->memUsage() + scene->bucket_spheres->index_bytes());
        setup = scene->bucket_setup_seconds;
      } else if (std::strcmp(m.name, "openvdb-recipe") == 0) {
        bytes = static_cast<double>(scene->grid->memUsage());
      } else if (std::strcmp(m.name, "celldda-pointdata") == 0) {
        bytes = static_cast<double>(scene->data_grid->memUsage() + scene->data_spheres->index_bytes());
        setup = scene->data_setup_seconds;
      } else if (std::strcmp(m.name, "openvdb-recipe-pointdata") == 0) {
        bytes = static_cast<double>(scene->data_grid->memUsage());
      } else if (std::strcmp(m.name, "embree") == 0) {
        bytes = static_cast<double>(scene->embree->bytes());
        setup = scene->embree->build_seconds();
      }
      const std::string any_columns =
          m.any ? std::to_string(any_missed) + " | " + std::to_string(any_spurious) : std::string("- | -");
      std::printf("| %s | %s | %zu | %llu | %llu | %llu | %llu | %s | %.1f | %.3f |\n", scene->name.c_str(), m.name,
                  count, (unsigned long long)with_hit, (unsigned long long)missed, (unsigned long long)spurious,
                  (unsigned long long)wrong, any_columns.c_str(), bytes / static_cast<double>(points), setup);
    }
  }
  std::printf("\nbytes per point: the grid (and celldda's reach tree) or Embree's device memory, beside the "
              "positions themselves (a PointDataGrid holds its own); set-up: celldda's PointIndexSpheres or "
              "PointDataSpheres, Embree's BVH build. The -pointdata rows are checked against celldda-pointdata "
              "(ids in the grid's order).\n");
}

}  // namespace
}  // namespace celldda::bench

int main(int argc, char** argv) {
  std::uint64_t seed = 20261217;
  bool quick = false;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--seed=", 7) == 0) seed = std::strtoull(argv[i] + 7, nullptr, 10);
    else if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else rest.push_back(argv[i]);
  }
  int rest_count = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_count, rest.data());
  benchmark::AddCustomContext("celldda_seed", std::to_string(seed));
  openvdb::initialize();
  std::vector<std::unique_ptr<celldda::bench::PointScene>> scenes;
  const std::size_t ray_count = quick ? 2000 : 20000;
  for (std::size_t count : {std::size_t{10000}, std::size_t{100000}, std::size_t{1000000}, std::size_t{10000000}}) {
    if (quick && count > 100000) continue;
    scenes.push_back(celldda::bench::make_scene(count, ray_count, seed));
  }
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  celldda::bench::register_benchmarks(scenes);
  benchmark::RunSpecifiedBenchmarks();
  celldda::bench::print_answers(scenes);
  return 0;
}
