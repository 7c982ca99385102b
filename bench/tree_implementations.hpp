// Every tree traversal the tree benchmarks compare, behind one interface, each in its own
// translation unit (tree_celldda_openvdb.cpp, tree_celldda_nanovdb.cpp,
// tree_baselines_openvdb.cpp, tree_baselines_nanovdb.cpp): celldda's hierarchical queries on
// either library's grid, celldda's flat exact voxel traversal filtered by the grid, and the
// peers' own ways to answer the same two questions. Rays are index-space float rays in node
// convention (voxel i is [i, i + 1), as OpenVDB and NanoVDB have it).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "celldda/ray.hpp"
#include "tree_scenes.hpp"

namespace celldda::bench {

/// The two questions a renderer asks most.
enum class TreeQuery : std::uint8_t {
  first,  ///< the first active voxel along the ray and its entry time
  spans,  ///< the time intervals the ray spends in active space
};

constexpr const char* tree_query_name(TreeQuery query) { return query == TreeQuery::first ? "first" : "spans"; }

/// One ray's answer, for the error measurement (untimed), and what the traversal stepped.
struct TreeAnswer {
  bool found = false;    ///< first: an active voxel was found
  Index3 ijk{};          ///< first: that voxel
  double t_enter = 0;    ///< first: its entry time as the implementation gives it
  std::vector<std::array<double, 2>> spans;  ///< spans: [t_enter, t_exit] each, in order
  /// What the traversal examined for this answer: blocks above the voxels (tree nodes, tiles,
  /// inactive blocks: each implementation's TU says what it counts) and voxels.
  std::uint64_t nodes = 0;
  std::uint64_t voxels = 0;
  bool counted = true;  ///< false: the stepping is inside the peer, out of a caller's reach
};

/// One implementation set up on one scene: set-up (views, accessors, the peers' own copies of
/// the tree) happens before any ray, in prepare().
class PreparedTree {
 public:
  virtual ~PreparedTree() = default;
  /// Answers every ray, consuming each answer as the benchmarks do (consume.hpp's
  /// DoNotOptimize); the number of rays answered with something (found, or some span).
  virtual std::uint64_t run_all(const std::vector<Ray<float>>& rays) = 0;
  /// One ray's answer and counts (may allocate: untimed).
  virtual TreeAnswer trace_one(const Ray<float>& ray) = 0;
};

/// A tree traversal.
struct TreeImplementation {
  const char* name;  ///< as in the benchmark names: celldda-tree-nanovdb, nanovdb-first-active, ...
  TreeQuery query;
  /// The precision its times are computed in: float (celldda and NanoVDB on float rays) or
  /// double (OpenVDB's math::Ray<double>, given the float ray exactly); the exact times are
  /// rounded to it for the comparison.
  bool double_times;
  std::unique_ptr<PreparedTree> (*prepare)(const TreeScene& scene);
};

std::vector<TreeImplementation> celldda_tree_openvdb();
std::vector<TreeImplementation> celldda_tree_nanovdb();
std::vector<TreeImplementation> openvdb_tree_baselines();
std::vector<TreeImplementation> nanovdb_tree_baselines();

/// All of them, celldda's first.
inline std::vector<TreeImplementation> all_tree_implementations() {
  std::vector<TreeImplementation> all = celldda_tree_nanovdb();
  for (const auto& i : celldda_tree_openvdb()) all.push_back(i);
  for (const auto& i : openvdb_tree_baselines()) all.push_back(i);
  for (const auto& i : nanovdb_tree_baselines()) all.push_back(i);
  return all;
}

/// The implementation type behind TreeImplementation::prepare: Query is constructed from the
/// scene and has `std::uint64_t run(const Ray<float>&)` (timed) and `TreeAnswer trace(const
/// Ray<float>&)`, so that each TU writes its traversal once and the loop over the rays is
/// inlined with it.
template <class Query>
class PreparedOf final : public PreparedTree {
 public:
  explicit PreparedOf(const TreeScene& scene) : query_(scene) {}
  std::uint64_t run_all(const std::vector<Ray<float>>& rays) override {
    std::uint64_t answered = 0;
    for (const Ray<float>& ray : rays) answered += query_.run(ray);
    return answered;
  }
  TreeAnswer trace_one(const Ray<float>& ray) override { return query_.trace(ray); }

 private:
  Query query_;
};

template <class Query>
TreeImplementation tree_implementation_of() {
  return {Query::name, Query::query, Query::double_times,
          [](const TreeScene& scene) -> std::unique_ptr<PreparedTree> { return std::make_unique<PreparedOf<Query>>(scene); }};
}

}  // namespace celldda::bench
