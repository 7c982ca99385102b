// What a fuzz target prints before it aborts: the ray in %a as a `celldda trace` input line,
// the command that replays it, and what went wrong. Shared by the targets.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "celldda/ray.hpp"
#include "ray_decoder.hpp"

namespace celldda::fuzz {

template <class T>
void print_ray(const Ray<T>& ray, const Choices& choices) {
  std::fprintf(stderr, "ray: %a %a %a %a %a %a %a %a\n", double(ray.origin[0]),
               double(ray.origin[1]), double(ray.origin[2]), double(ray.direction[0]),
               double(ray.direction[1]), double(ray.direction[2]), double(ray.t0), double(ray.t1));
  std::fprintf(
      stderr, "replay: celldda trace --convention %s --precision %s --level %u --mode %s\n",
      choices.grid.convention == Convention::cell ? "cell" : "node",
      std::is_same_v<T, float> ? "float" : "double", choices.grid.level, mode_name(choices.mode));
  if (choices.requested_level != choices.grid.level)
    std::fprintf(stderr, "requested level: %u (above max_level)\n", choices.requested_level);
}

/// Prints the ray and `what`, then aborts: libFuzzer keeps the input as a crash artifact, the
/// replay build's ctest test fails.
template <class T>
[[noreturn]] void fail(const Ray<T>& ray, const Choices& choices, const char* what) {
  print_ray(ray, choices);
  std::fprintf(stderr, "%s\n", what);
  std::abort();
}

}  // namespace celldda::fuzz
