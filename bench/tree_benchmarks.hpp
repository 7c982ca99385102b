// The tree benchmarks' registration (tree_benchmarks.cpp), called by celldda-bench's main.
#pragma once

#include <cstdint>

namespace celldda::bench {

/// Builds the scenes and registers one benchmark per query, implementation and scene:
///   <query>/<implementation>/node/float/<scene>   counter ns_per_ray
/// (query: first or spans; tree_implementations.hpp lists the implementations).
void register_tree_benchmarks(std::uint64_t seed, bool quick);

}  // namespace celldda::bench
