#include "transition_times.hpp"

namespace celldda::props {

template <class T>
std::optional<Transition> transition(const Ray<T>& ray, Grid grid, const Index3& from, const Index3& to) {
  const std::int64_t edge = std::int64_t{1} << grid.level;
  // Block b spans [b - h, b + D - h): it is left upward at b + D - h, downward at b - h.
  const mpq_class h = grid.convention == Convention::cell ? mpq_class(1, 2) : mpq_class(0);
  Transition step;
  bool first = true;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t delta = std::int64_t{to[a]} - from[a];
    if (delta == 0) continue;
    const T d = ray.direction[a];
    if (!((delta == edge && d > 0) || (delta == -edge && d < 0))) return std::nullopt;
    const std::int64_t boundary_block = delta > 0 ? to[a] : from[a];
    const mpq_class time = (mpq_class(static_cast<long>(boundary_block)) - h - exact_value(ray.origin[a])) / exact_value(d);
    (delta > 0 ? step.plus_axes : step.minus_axes) |= 1u << a;
    if (first) step.time = time;
    else if (time != step.time) step.simultaneous = false;
    first = false;
  }
  if (first) return std::nullopt;
  return step;
}

template std::optional<Transition> transition<float>(const Ray<float>&, Grid, const Index3&, const Index3&);
template std::optional<Transition> transition<double>(const Ray<double>&, Grid, const Index3&, const Index3&);

}  // namespace celldda::props
