// Every traversal the benchmarks compare, behind one interface: celldda's three modes and the
// OpenVDB and NanoVDB DDAs they are measured against. Each implementation lives in its own
// translation unit (OpenVDB's and NanoVDB's headers are heavy and do not mix), and each loops
// over a whole ray set inside that unit, so a benchmark pays one indirect call a pass and the
// traversal and its consumer are inlined together, the same way for all.
#pragma once

#include <cstdint>
#include <vector>

#include "celldda/exact/path_counts.hpp"
#include "celldda/ray.hpp"

namespace celldda::bench {

/// What one traversal of one ray did.
struct Outcome {
  std::uint64_t entries = 0;      ///< entries consumed
  bool truncated = false;         ///< cut at the cap
  bool rejected = false;          ///< refused the ray (celldda's validation)
  exact::PathCounts path_counts;  ///< celldda's exact decisions and their fallbacks
};

/// One ray's list as an implementation gives it, for the error measurement.
template <class T>
struct Traced {
  std::vector<Entry<T>> entries;
  Outcome outcome;
};

/// A traversal. In cell convention the baselines trace the origin + 1/2 in nodes, as the
/// seed's recipe goes; in node convention they trace the ray as it is.
template <class T>
struct Implementation {
  const char* name;  ///< as in the benchmark names: celldda-exact, openvdb-dda, ...
  /// Traverses every ray under the cap, consuming each entry (consume.hpp); the entries.
  std::uint64_t (*traverse_all)(const std::vector<Ray<T>>& rays, Convention convention,
                                std::uint64_t cap);
  /// Only sets up each ray's traversal (what a step does not repeat); the rays set up.
  std::uint64_t (*set_up_all)(const std::vector<Ray<T>>& rays, Convention convention);
  /// One ray's list.
  Traced<T> (*trace_one)(const Ray<T>& ray, Convention convention, std::uint64_t cap);
};

template <class T>
std::vector<Implementation<T>> celldda_modes();
template <class T>
std::vector<Implementation<T>> openvdb_baselines();
template <class T>
std::vector<Implementation<T>> nanovdb_baselines();

/// All of them, celldda's modes first.
template <class T>
std::vector<Implementation<T>> all_implementations() {
  std::vector<Implementation<T>> all = celldda_modes<T>();
  for (const auto& i : openvdb_baselines<T>()) all.push_back(i);
  for (const auto& i : nanovdb_baselines<T>()) all.push_back(i);
  return all;
}

}  // namespace celldda::bench
