// How RapidCheck prints a counterexample: a ray as the eight hex floats of one `celldda trace`
// input line (paste it into `celldda trace --precision float|double` to replay), a grid as the
// tool's options.
#pragma once

#include <cstdio>
#include <ostream>
#include <type_traits>

#include "celldda/ray.hpp"

namespace celldda {

template <class T>
void showValue(const Ray<T>& ray, std::ostream& os) {
  char line[400];
  std::snprintf(line, sizeof line, "%a %a %a %a %a %a %a %a", double(ray.origin[0]),
                double(ray.origin[1]), double(ray.origin[2]), double(ray.direction[0]),
                double(ray.direction[1]), double(ray.direction[2]), double(ray.t0), double(ray.t1));
  os << line << (std::is_same_v<T, float> ? "  (--precision float)" : "  (--precision double)");
}

inline void showValue(Convention convention, std::ostream& os) {
  os << (convention == Convention::cell ? "cell" : "node");
}

inline void showValue(const Grid& grid, std::ostream& os) {
  os << "--convention ";
  showValue(grid.convention, os);
  os << " --level " << grid.level;
}

}  // namespace celldda
