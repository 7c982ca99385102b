// The benchmarks' names, shared by the timed benchmarks (benchmarks.cpp) and their instruction
// counts (instruction_counts.cpp), so that a script can join the two:
//   step/<implementation>/<convention>/<precision>/<ray set>
//   setup/<implementation>/<convention>/<precision>/short
#pragma once

#include <string>
#include <type_traits>

#include "celldda/ray.hpp"
#include "ray_sets.hpp"

namespace celldda::bench {

inline const char* convention_name(Convention c) { return c == Convention::cell ? "cell" : "node"; }

template <class T>
constexpr const char* precision_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

template <class T>
std::string step_benchmark_name(const char* implementation, Convention convention, RaySet set) {
  return std::string("step/") + implementation + "/" + convention_name(convention) + "/" + precision_name<T>() +
         "/" + ray_set_name(set);
}

template <class T>
std::string setup_benchmark_name(const char* implementation, Convention convention) {
  return std::string("setup/") + implementation + "/" + convention_name(convention) + "/" + precision_name<T>() +
         "/short";
}

}  // namespace celldda::bench
