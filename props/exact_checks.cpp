#include "exact_checks.hpp"

namespace celldda::props {

template <class T>
Index3 block_at(const Ray<T>& ray, Grid grid, const mpq_class& t) {
  const mpq_class h = grid.convention == Convention::cell ? mpq_class(1, 2) : mpq_class(0);
  const mpz_class edge = mpz_class(1) << grid.level;
  Index3 origin{};
  for (int a = 0; a < 3; ++a) {
    const mpq_class x = exact_value(ray.origin[a]) + t * exact_value(ray.direction[a]) + h;
    mpz_class block;
    mpz_fdiv_q(block.get_mpz_t(), x.get_num_mpz_t(), mpz_class(x.get_den() * edge).get_mpz_t());
    origin[a] = static_cast<std::int32_t>(mpz_class(block * edge).get_si());
  }
  return origin;
}

template <class T>
std::optional<Transition> transition(const Ray<T>& ray, Grid grid, const Index3& from,
                                     const Index3& to) {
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
    const mpq_class time =
        (mpq_class(static_cast<long>(boundary_block)) - h - exact_value(ray.origin[a])) /
        exact_value(d);
    (delta > 0 ? step.plus_axes : step.minus_axes) |= 1u << a;
    if (first)
      step.time = time;
    else if (time != step.time)
      step.simultaneous = false;
    first = false;
  }
  if (first) return std::nullopt;
  return step;
}

template Index3 block_at<float>(const Ray<float>&, Grid, const mpq_class&);
template Index3 block_at<double>(const Ray<double>&, Grid, const mpq_class&);
template std::optional<Transition> transition<float>(const Ray<float>&, Grid, const Index3&,
                                                     const Index3&);
template std::optional<Transition> transition<double>(const Ray<double>&, Grid, const Index3&,
                                                      const Index3&);

}  // namespace celldda::props
