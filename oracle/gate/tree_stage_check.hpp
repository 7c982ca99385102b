// The tree stage's check of one grid, for any grid type (tree_stage_grids.hpp's overloads):
// seeded rays aimed at the grid's active voxels and tiles, in index space and in world space
// through the map the grid holds, each in both conventions and both precisions; every query
// through the OpenVDB view and through the NanoVDB grid openToNanoVDB makes, compared query by
// query with the oracle's brute force (tests/support/tree_reference_answers.hpp,
// crossing_difference.hpp: the comparisons the OpenVDB tests use).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nanovdb/util/OpenToNanoVDB.h>
#include <openvdb/openvdb.h>

#include "celldda/tree/zero_crossing.hpp"
#include "celldda/world/world_tree.hpp"
#include "celldda_nanovdb/tree_view.hpp"
#include "celldda_nanovdb/world.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "celldda_openvdb/world.hpp"
#include "support/crossing_difference.hpp"
#include "support/nano_copy.hpp"
#include "support/trace_list.hpp"
#include "support/tree_answers.hpp"
#include "support/tree_reference_answers.hpp"
#include "tree_stage_grids.hpp"

namespace celldda::gate::tree_check {

// A level's node list is not derived past this many entries (a ray across the near-empty
// scene's 2^21-voxel box meets about 3 * 2^21 / 4096 = 1536 top-level blocks; the cap only
// bounds rarer longer lists, counted as not compared).
constexpr std::size_t node_cap = 20000;

// SplitMix64: the rays' only random source.
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
};

// Ray n of grid g in a space: its generator depends on (seed, g, space, n) only.
inline Random random_for(std::uint64_t seed, std::size_t grid, bool world, std::uint64_t n) {
  Random mixer{seed};
  Random r{mixer.next() ^ (0x632be59bd9b4e019ull * (2 * grid + world + 1))};
  r.state ^= n * 0xd6e8feb86659fd93ull;
  r.next();
  return r;
}

// Where rays aim: every active voxel, and every active tile as its box.
struct Targets {
  std::vector<openvdb::Coord> voxels;
  std::vector<openvdb::CoordBBox> tiles;
};

template <class TreeT>
Targets targets_of(const TreeT& tree) {
  Targets t;
  for (auto v = tree.cbeginValueOn(); v; ++v) {
    if (v.isVoxelValue()) t.voxels.push_back(v.getCoord());
    else t.tiles.push_back(v.getBoundingBox());
  }
  return t;
}

// An index-space ray aimed at the targets, in double: half from a point 80 voxels away
// through one target (t in [0, 2]: through it and as far beyond), half from one target to
// another (across the space between); one in four from an origin on the half-integer lattice
// (boundaries and centres), one in eight with a zero direction component (parallel to
// boundary planes), one in six with infinite ends. A tile is aimed at one time in four.
struct IndexRay {
  std::array<double, 3> origin, direction;
  bool infinite;
};

inline IndexRay aimed_ray(const Targets& targets, Random& r, std::uint64_t n) {
  const auto pick = [&] {
    openvdb::CoordBBox box;
    if (!targets.tiles.empty() && (targets.voxels.empty() || r.next() % 4 == 0)) {
      box = targets.tiles[r.next() % targets.tiles.size()];
    } else {
      const openvdb::Coord c = targets.voxels[r.next() % targets.voxels.size()];
      box = openvdb::CoordBBox(c, c);
    }
    std::array<double, 3> p;
    for (int a = 0; a < 3; ++a)
      p[a] = box.min()[a] + r.unit() * (double(box.max()[a]) - box.min()[a] + 1) - 0.5;
    return p;
  };
  IndexRay ray;
  const std::array<double, 3> to = pick();
  if (n % 2 == 0) {
    std::array<double, 3> away;
    double length = 0;
    for (int a = 0; a < 3; ++a) {
      away[a] = r.unit() - 0.5;
      length += away[a] * away[a];
    }
    length = std::max(std::sqrt(length), 1e-3);
    for (int a = 0; a < 3; ++a) ray.origin[a] = to[a] + away[a] * (80 / length);
  } else {
    ray.origin = pick();
  }
  if (n % 4 == 3)
    for (double& x : ray.origin) x = std::round(2 * x) / 2;
  for (int a = 0; a < 3; ++a) ray.direction[a] = to[a] - ray.origin[a];
  if (n % 8 == 7) ray.direction[r.next() % 3] = 0;
  if (ray.direction == std::array<double, 3>{0, 0, 0}) ray.direction = {1, 0.5, 0.25};
  ray.infinite = n % 6 == 5;
  return ray;
}

template <class T>
Ray<T> to_ray(const IndexRay& r, const oracle::WorldMap* world) {
  Ray<T> ray;
  for (int a = 0; a < 3; ++a) {
    // World space: the index-space points through the scene's transform, world = T + s index.
    const double o = world ? world->translation[a] + world->scale[a] * r.origin[a] : r.origin[a];
    const double d = world ? world->scale[a] * r.direction[a] : r.direction[a];
    ray.origin[a] = static_cast<T>(o);
    ray.direction[a] = static_cast<T>(d);
  }
  constexpr T infinity = std::numeric_limits<T>::infinity();
  ray.t0 = r.infinite ? -infinity : T(0);
  ray.t1 = r.infinite ? infinity : T(2);
  return ray;
}

// --tree-corrupt: the first item of a query's answer one ulp later, so that the stage must
// report it (the test that proves the stage can fail).
template <class T>
T nudged(T t) {
  return std::nextafter(t, std::numeric_limits<T>::infinity());
}

template <class T, int Depth>
void corrupt(testing::TreeAnswers<T, Depth>& a, const std::string& query) {
  if (query == "active" && !a.active.empty()) a.active.front().t_exit = nudged(a.active.front().t_exit);
  if (query == "active-whole" && !a.whole.empty()) a.whole.front().t_exit = nudged(a.whole.front().t_exit);
  if (query == "first" && a.first) a.first->t_enter = nudged(a.first->t_enter);
  if (query == "spans" && !a.spans.empty()) a.spans.front().t_exit = nudged(a.spans.front().t_exit);
  if (query == "nodes" && !a.nodes[0].empty()) a.nodes[0].front().t_exit = nudged(a.nodes[0].front().t_exit);
}

// What one worker found: its rows and its first differences.
struct Partial {
  std::map<TreeRowKey, TreeRowCounts> rows;
  std::vector<TreeFailure> failures;
};

template <class GridT>
class GridCheck {
  using TreeT = typename GridT::TreeType;
  using NanoBuild = testing::NanoBuildOf<TreeT>;
  using OpenView = vdb::TreeView<TreeT>;
  using NanoView = nano::TreeView<nanovdb::NanoTree<NanoBuild>>;

 public:
  GridCheck(const GridT& grid, const nanovdb::NanoGrid<NanoBuild>& nano_grid, const TreeGridJob& job,
            const TreeStageOptions& options, const world::AxisMap& open_map, const world::AxisMap& nano_map)
      : grid_(grid),
        open_(vdb::view_of(grid)),
        nano_(nano::view_of(nano_grid)),
        job_(job),
        options_(options),
        open_map_(open_map),
        nano_map_(nano_map) {}

  // Every precision and convention of ray n in a space.
  void check(const IndexRay& ray, bool world, std::uint64_t n, Partial& out) const {
    for (Convention convention : {Convention::cell, Convention::node}) {
      check_one(to_ray<double>(ray, world ? &job_.map : nullptr), convention, world, n, out);
      check_one(to_ray<float>(ray, world ? &job_.map : nullptr), convention, world, n, out);
    }
  }

 private:
  template <class T>
  void check_one(const Ray<T>& ray, Convention convention, bool world, std::uint64_t n, Partial& out) const {
    const auto reference =
        testing::tree_reference(grid_.tree(), ray, convention, world ? job_.map : oracle::WorldMap{});
    const std::vector<oracle::ExactEntry> active = reference.active_voxels();
    const auto want = testing::reference_answers<T>(grid_.tree(), reference, active, node_cap);
    auto open = world ? testing::library_answers(open_, ray, convention, open_map_)
                      : testing::library_answers(open_, ray, convention);
    auto nano = world ? testing::library_answers(nano_, ray, convention, nano_map_)
                      : testing::library_answers(nano_, ray, convention);
    corrupt(open, options_.corrupt);
    corrupt(nano, options_.corrupt);
    for (testing::Query query : testing::all_queries) {
      TreeRowCounts& row = out.rows[{job_.label, testing::query_name(query), convention, sizeof(T) == 4, world}];
      if (query == testing::Query::nodes && !want.nodes_known) {
        ++row.not_compared;
        continue;
      }
      tally(row, holds_something(query, want), testing::query_difference(query, open, want),
            testing::query_difference(query, nano, want), ray, convention, world, n, testing::query_name(query), out);
    }
    if constexpr (tree::has_values_v<OpenView> && tree::has_values_v<NanoView>) {
      if (!job_.zero_crossing) return;
      const auto want_crossing = reference.zero_crossing(active);
      auto open_crossing = world ? tree::first_zero_crossing(open_, open_map_, ray, convention)
                                 : tree::first_zero_crossing(open_, ray, convention);
      auto nano_crossing = world ? tree::first_zero_crossing(nano_, nano_map_, ray, convention)
                                 : tree::first_zero_crossing(nano_, ray, convention);
      const auto corrupt_crossing = [&](auto& c) {
        if (options_.corrupt == "zero-crossing" && c.outcome == tree::CrossingOutcome::found)
          c.crossing.entry.t_enter = nudged(c.crossing.entry.t_enter);
      };
      corrupt_crossing(open_crossing);
      corrupt_crossing(nano_crossing);
      tally(out.rows[{job_.label, "zero-crossing", convention, sizeof(T) == 4, world}], want_crossing.found,
            testing::crossing_difference(open_crossing, want_crossing),
            testing::crossing_difference(nano_crossing, want_crossing), ray, convention, world, n, "zero-crossing",
            out);
    }
  }

  template <class T, int Depth>
  static bool holds_something(testing::Query query, const testing::TreeAnswers<T, Depth>& a) {
    switch (query) {
      case testing::Query::active: return !a.active.empty();
      case testing::Query::whole: return !a.whole.empty();
      case testing::Query::first: return a.first.has_value();
      case testing::Query::spans: return !a.spans.empty();
      case testing::Query::nodes: return !a.nodes[0].empty();
    }
    return false;
  }

  template <class T>
  void tally(TreeRowCounts& row, bool nonempty, const std::string& open, const std::string& nano, const Ray<T>& ray,
             Convention convention, bool world, std::uint64_t n, const char* query, Partial& out) const {
    ++row.rays;
    row.nonempty += nonempty;
    if (open.empty() && nano.empty()) return;
    ++row.differences;
    row.openvdb += !open.empty();
    row.nanovdb += !nano.empty();
    if (out.failures.size() >= options_.printed) return;
    char head[400];
    std::snprintf(head, sizeof head, "FAIL tree %s, %s, %s space, %s, %s: ray %llu (seed %llu)\n  ray: %s\n",
                  job_.label.c_str(), query, world ? "world" : "index",
                  convention == Convention::cell ? "cell" : "node", sizeof(T) == 4 ? "float" : "double",
                  (unsigned long long)n, (unsigned long long)options_.seed, testing::ray_text(ray).c_str());
    std::string text = head;
    if (!open.empty()) text += "  through the OpenVDB adapter: " + open + "\n";
    if (!nano.empty()) text += "  through the NanoVDB adapter: " + nano + "\n";
    text += "  reproduce: celldda-gate --rays 0 --tree-kinds " + job_.kind + " --tree-rays " + std::to_string(n + 1) +
            " --seed " + std::to_string(options_.seed) +
            (options_.corrupt.empty() ? "" : " --tree-corrupt " + options_.corrupt) + "\n";
    out.failures.push_back({job_.label, n, text});
  }

  const GridT& grid_;
  OpenView open_;
  NanoView nano_;
  const TreeGridJob& job_;
  const TreeStageOptions& options_;
  world::AxisMap open_map_;
  world::AxisMap nano_map_;
};

// The shortest decimals that read back as each component.
inline std::string vec_text(const std::array<double, 3>& v) {
  std::string text;
  for (int a = 0; a < 3; ++a) {
    char number[40];
    for (int digits = 1; digits <= 17; ++digits) {
      std::snprintf(number, sizeof number, "%.*g", digits, v[a]);
      if (std::strtod(number, nullptr) == v[a]) break;
    }
    text += (a ? "," : "") + std::string(number);
  }
  return text;
}

// The whole check of one grid (tree_stage_grids.hpp).
template <class GridT>
void check_any_grid(const GridT& grid, const TreeGridJob& job, const TreeStageOptions& options,
                    TreeStageResult& result) {
  using TreeT = typename GridT::TreeType;
  using NanoBuild = testing::NanoBuildOf<TreeT>;
  const auto handle = nanovdb::openToNanoVDB<nanovdb::HostBuffer, TreeT, NanoBuild>(grid);
  const nanovdb::NanoGrid<NanoBuild>* nano_grid = handle.template grid<NanoBuild>();
  const vdb::World open_world = vdb::world_of(grid);
  const Targets targets = targets_of(grid.tree());
  if (nano_grid == nullptr) {
    result.setup_error = job.label + ": openToNanoVDB made no grid";
    return;
  }
  const nano::World nano_world = nano::world_of(*nano_grid);
  if (open_world.error != world::MapError::none || nano_world.error != world::MapError::none) {
    result.setup_error = job.label + ": its transform is not axis-aligned to an adapter";
    return;
  }
  if (targets.voxels.empty() && targets.tiles.empty()) {
    result.setup_error = job.label + ": no active voxel to aim at";
    return;
  }
  result.scenes.push_back(job.label + ": " + grid.type() + ", " + std::to_string(grid.activeVoxelCount()) +
                          " active voxels, " + std::to_string(grid.tree().leafCount()) + " leaves, " +
                          std::to_string(targets.tiles.size()) + " active tiles; world: voxel size " +
                          vec_text(job.asked.scale) + " (held: " + vec_text(job.map.scale) + "), translation " +
                          vec_text(job.asked.translation) + " (held: " + vec_text(job.map.translation) + ")");

  const GridCheck<GridT> check(grid, *nano_grid, job, options, open_world.map, nano_world.map);
  std::atomic<std::uint64_t> next{0};
  const std::uint64_t items = 2 * options.rays;  // index space, then world space
  std::vector<Partial> partials(std::max(1u, options.threads));
  std::vector<std::thread> workers;
  for (Partial& partial : partials)
    workers.emplace_back([&, p = &partial] {
      for (std::uint64_t item; (item = next.fetch_add(1)) < items;) {
        const bool world = item >= options.rays;
        const std::uint64_t n = world ? item - options.rays : item;
        Random r = random_for(options.seed, job.number, world, n);
        check.check(aimed_ray(targets, r, n), world, n, *p);
      }
    });
  for (std::thread& w : workers) w.join();
  std::vector<TreeFailure> failures;
  for (const Partial& p : partials) {
    for (const auto& [key, counts] : p.rows) result.rows[key] += counts;
    failures.insert(failures.end(), p.failures.begin(), p.failures.end());
  }
  std::sort(failures.begin(), failures.end(), [](const TreeFailure& a, const TreeFailure& b) { return a.ray < b.ray; });
  for (TreeFailure& f : failures)
    if (result.failures.size() < options.printed) result.failures.push_back(std::move(f));
}

}  // namespace celldda::gate::tree_check
