// celldda-bench-tree-errors: the error beside the tree benchmarks' times. Answers every ray of
// every scene once with every tree implementation (untimed, the same scenes and rays as
// celldda-bench from the same seed) and compares each answer with the oracle's brute force
// (oracle/trees' TreeReference: its own exact voxel traversal filtered by OpenVDB's
// isValueOn), and averages what each implementation stepped. Writes JSON:
//   celldda-bench-tree-errors [--seed=N] [--quick] [--out=FILE]
// Per implementation and scene: rays; answered (found, or some span); differs: the answer is
// not the exact one (first: another voxel or none, or the entry time is not the exact one
// correctly rounded; spans: another number of spans, or an end not the exact one correctly
// rounded), split into wrong (first: the voxel or whether there is one; spans: the number of
// spans) and time_only (the rest); nodes_per_ray and voxels_per_ray (null where not counted).
// Times are compared in the precision the implementation computes in (float for celldda and
// NanoVDB, double for OpenVDB's math::Ray<double>).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "celldda_oracle_trees/tree_reference.hpp"
#include "ray_sets.hpp"
#include "tree_implementations.hpp"
#include "tree_scene_openvdb.hpp"
#include "tree_scenes.hpp"

namespace celldda::bench {
namespace {

using oracle::trees::ExactSpan;
using oracle::trees::TreeReference;

struct Exact {
  std::vector<oracle::ExactEntry> active;
  std::vector<ExactSpan> spans;
};

double rounded(const oracle::trees::Rational& t, bool double_times) {
  return double_times ? oracle::trees::rounded<double>(t) : oracle::trees::rounded<float>(t);
}

struct Figures {
  std::uint64_t rays = 0, answered = 0, wrong = 0, time_only = 0, nodes = 0, voxels = 0;
  bool counted = true;

  void add(const Exact& exact, const TreeAnswer& answer, TreeQuery query, bool double_times) {
    ++rays;
    counted = counted && answer.counted;
    nodes += answer.nodes;
    voxels += answer.voxels;
    if (query == TreeQuery::first) {
      answered += answer.found;
      if (answer.found != !exact.active.empty() || (answer.found && answer.ijk != exact.active.front().ijk)) {
        ++wrong;
      } else if (answer.found && answer.t_enter != rounded(exact.active.front().t_enter, double_times)) {
        ++time_only;
      }
      return;
    }
    answered += !answer.spans.empty();
    if (answer.spans.size() != exact.spans.size()) {
      ++wrong;
      return;
    }
    for (std::size_t i = 0; i < answer.spans.size(); ++i) {
      if (answer.spans[i][0] != rounded(exact.spans[i].t_enter, double_times) ||
          answer.spans[i][1] != rounded(exact.spans[i].t_exit, double_times)) {
        ++time_only;
        return;
      }
    }
  }
};

void write_figures(std::ostream& out, const TreeImplementation& implementation, const TreeScene& scene,
                   const Figures& f, bool& first) {
  const auto per_ray = [&](std::uint64_t total) {
    return f.counted ? std::to_string(static_cast<double>(total) / static_cast<double>(f.rays)) : std::string("null");
  };
  out << (first ? "" : ",\n") << "    {\"query\": \"" << tree_query_name(implementation.query)
      << "\", \"implementation\": \"" << implementation.name << "\", \"scene\": \"" << scene.name
      << "\", \"rays\": " << f.rays << ", \"answered\": " << f.answered
      << ", \"differs\": " << f.wrong + f.time_only << ", \"wrong\": " << f.wrong
      << ", \"time_only\": " << f.time_only << ", \"nodes_per_ray\": " << per_ray(f.nodes)
      << ", \"voxels_per_ray\": " << per_ray(f.voxels) << "}";
  first = false;
}

void measure(std::ostream& out, std::uint64_t seed, bool quick) {
  const std::vector<TreeScene> scenes = make_tree_scenes(seed, quick);
  const std::vector<TreeImplementation> implementations = all_tree_implementations();
  out << "  \"scenes\": [\n";
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const openvdb::FloatTree& tree = scenes[s].openvdb->grid->tree();
    out << "    {\"scene\": \"" << scenes[s].name << "\", \"grid\": \"" << scenes[s].grid
        << "\", \"rays\": " << scenes[s].rays.size() << ", \"leaves\": " << tree.leafCount()
        << ", \"active_voxels\": " << tree.activeVoxelCount() << ", \"active_tiles\": " << tree.activeTileCount()
        << "}" << (s + 1 < scenes.size() ? ",\n" : "\n");
  }
  out << "  ],\n  \"results\": [\n";
  bool first = true;
  for (const TreeScene& scene : scenes) {
    std::fprintf(stderr, "tree errors: %s (%zu rays): the brute force\n", scene.name.c_str(), scene.rays.size());
    std::vector<Exact> exact;
    exact.reserve(scene.rays.size());
    for (const Ray<float>& ray : scene.rays) {
      const TreeReference<openvdb::FloatTree> reference(
          scene.openvdb->grid->tree(),
          {ray.origin[0], ray.origin[1], ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2]}, ray.t0,
          ray.t1, Convention::node);
      Exact e;
      e.active = reference.active_voxels();
      e.spans = reference.spans(e.active);
      exact.push_back(std::move(e));
    }
    for (const TreeImplementation& implementation : implementations) {
      std::fprintf(stderr, "tree errors: %s %s %s\n", scene.name.c_str(), tree_query_name(implementation.query),
                   implementation.name);
      const std::unique_ptr<PreparedTree> prepared = implementation.prepare(scene);
      Figures figures;
      for (std::size_t r = 0; r < scene.rays.size(); ++r)
        figures.add(exact[r], prepared->trace_one(scene.rays[r]), implementation.query, implementation.double_times);
      write_figures(out, implementation, scene, figures, first);
    }
  }
  out << "\n  ]\n";
}

}  // namespace
}  // namespace celldda::bench

int main(int argc, char** argv) {
  using namespace celldda::bench;
  std::uint64_t seed = default_seed;  // celldda-bench's, so that both build the same scenes
  bool quick = false;
  std::string out_path;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--seed=", 7) == 0) {
      seed = std::strtoull(argv[i] + 7, nullptr, 0);
    } else if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strncmp(argv[i], "--out=", 6) == 0) {
      out_path = argv[i] + 6;
    } else {
      std::fprintf(stderr, "usage: celldda-bench-tree-errors [--seed=N] [--quick] [--out=FILE]\n");
      return 2;
    }
  }
  std::fprintf(stderr, "tree errors: seed %llu%s\n", static_cast<unsigned long long>(seed), quick ? " (quick)" : "");
  std::ofstream file;
  if (!out_path.empty()) file.open(out_path);
  std::ostream& out = out_path.empty() ? std::cout : file;
  out << "{\n  \"seed\": " << seed << ",\n  \"quick\": " << (quick ? "true" : "false") << ",\n";
  measure(out, seed, quick);
  out << "}\n";
  return out ? 0 : 1;
}
