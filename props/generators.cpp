#include "generators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "exactness.hpp"
#include "support/extreme_rays.hpp"

namespace celldda::props {
namespace {

// Any integer in [low, high], drawn from the whole range whatever the size, shrinking toward low.
rc::Gen<std::int64_t> any_in(std::int64_t low, std::int64_t high) {
  return rc::gen::resize(rc::kNominalSize, rc::gen::inRange<std::int64_t>(low, high + 1));
}

rc::Gen<int> either_sign() { return rc::gen::element(1, -1); }

// The smallest subnormal of T is 2^-min_exponent.
template <class T>
constexpr int min_exponent = std::numeric_limits<T>::digits - std::numeric_limits<T>::min_exponent;

template <class T>
bool moving(const std::array<T, 3>& d) {
  return d[0] != 0 || d[1] != 0 || d[2] != 0;
}

template <class T>
struct Range {
  T t0;
  T t1;
};

// t1 = RN_T(t0 + length) >= t0, since rounding is monotone and t0 is a T.
template <class T>
Range<T> range_from(T t0, double length) {
  return {t0, static_cast<T>(static_cast<double>(t0) + length)};
}

template <class T>
rc::Gen<T> start_time() {
  return rc::gen::weightedOneOf<T>({
      {3, rc::gen::just(T(0))},
      {2, rc::gen::map(small_integer(32), [](std::int64_t k) { return static_cast<T>(k) / 4; })},
      {1, uniform_value<T>(8)},
      {1, beside_integer_or_half<T>(8)},
  });
}

// A length in [0, 32]: on eighths (crossings land on lattice times) or anywhere.
rc::Gen<double> short_length() {
  return rc::gen::weightedOneOf<double>({
      {3, rc::gen::map(any_in(0, 256), [](std::int64_t k) { return static_cast<double>(k) / 8; })},
      {2, rc::gen::map(any_in(0, std::int64_t{1} << 52),
                       [](std::int64_t k) { return std::ldexp(double(k), -47); })},
  });
}

template <class T>
rc::Gen<Range<T>> short_range() {
  return rc::gen::exec([] { return range_from<T>(*start_time<T>(), *short_length()); });
}

template <class T>
rc::Gen<std::array<T, 3>> three(rc::Gen<T> component) {
  return rc::gen::exec([component] {
    return std::array<T, 3>{*component, *component, *component};
  });
}

template <class T>
Ray<T> make_ray(const std::array<T, 3>& origin, const std::array<T, 3>& direction, Range<T> range) {
  return Ray<T>{origin, direction, range.t0, range.t1};
}

}  // namespace

rc::Gen<std::int64_t> small_integer(std::int64_t limit) {
  // Zigzag: 0, 1, 2, 3, 4 ... become 0, -1, 1, -2, 2 ..., so shrinking goes toward 0.
  return rc::gen::map(any_in(0, 2 * limit),
                      [](std::int64_t v) { return v % 2 == 0 ? v / 2 : -(v + 1) / 2; });
}

template <class T>
rc::Gen<T> integer_or_half(int limit) {
  return rc::gen::map(small_integer(2 * limit),
                      [](std::int64_t k) { return static_cast<T>(k) / 2; });
}

template <class T>
rc::Gen<T> beside_integer_or_half(int limit) {
  return rc::gen::exec([limit] {
    T value = *integer_or_half<T>(limit);
    const T toward = *either_sign() > 0 ? std::numeric_limits<T>::infinity()
                                        : -std::numeric_limits<T>::infinity();
    for (std::int64_t steps = *any_in(1, 4); steps > 0; --steps)
      value = std::nextafter(value, toward);
    return value;
  });
}

template <class T>
rc::Gen<T> huge_coordinate() {
  return rc::gen::exec([] {
    const int exponent = static_cast<int>(*any_in(20, 29));
    const double base = std::ldexp(1.0, exponent);
    // Exact in double: below 2^31 with at most 52 fraction bits below 2^exponent.
    const double offset = *rc::gen::oneOf(
        rc::gen::map(any_in(0, (std::int64_t{1} << (exponent + 1)) - 1),
                     [](std::int64_t k) { return static_cast<double>(k) / 2; }),
        rc::gen::map(any_in(0, (std::int64_t{1} << 52) - 1),
                     [base](std::int64_t k) { return std::ldexp(double(k), -52) * base; }));
    return static_cast<T>(*either_sign() * (base + offset));
  });
}

template <class T>
rc::Gen<T> uniform_value(double limit) {
  return rc::gen::map(small_integer(std::int64_t{1} << 52), [limit](std::int64_t k) {
    return static_cast<T>(std::ldexp(double(k), -52) * limit);
  });
}

template <class T>
rc::Gen<T> decimal_value() {
  return rc::gen::map(small_integer(200), [](std::int64_t k) { return static_cast<T>(k) / T(10); });
}

template <class T>
rc::Gen<T> tiny_component() {
  return rc::gen::exec([] {
    constexpr int fraction_bits = std::numeric_limits<T>::digits - 1;
    const T significand =
        1 + std::ldexp(static_cast<T>(*any_in(0, (std::int64_t{1} << fraction_bits) - 1)),
                       -fraction_bits);
    const int exponent = static_cast<int>(*any_in(0, min_exponent<T>));
    return static_cast<T>(*either_sign()) * std::ldexp(significand, -exponent);
  });
}

template <class T>
rc::Gen<T> signed_zero() {
  return rc::gen::element(T(0), T(-0.0));
}

template <class T>
rc::Gen<T> coordinate() {
  return rc::gen::weightedOneOf<T>({
      {4, integer_or_half<T>(20)},
      {3, beside_integer_or_half<T>(20)},
      {3, uniform_value<T>(32)},
      {1, huge_coordinate<T>()},
      {1, decimal_value<T>()},
      {1, signed_zero<T>()},
  });
}

template <class T>
rc::Gen<T> direction_component() {
  return rc::gen::weightedOneOf<T>({
      {4, rc::gen::map(small_integer(4), [](std::int64_t k) { return static_cast<T>(k); })},
      {1, signed_zero<T>()},
      {2, tiny_component<T>()},
      {2, uniform_value<T>(4)},
      {1, rc::gen::exec([] {
         return std::ldexp(static_cast<T>(*small_integer(7)), -static_cast<int>(*any_in(1, 4)));
       })},
  });
}

template <class T>
rc::Gen<std::array<T, 3>> integer_ratio_direction() {
  const auto component =
      rc::gen::map(small_integer(3), [](std::int64_t k) { return static_cast<T>(k); });
  return rc::gen::suchThat(three<T>(component), moving<T>);
}

template <class T>
rc::Gen<std::array<T, 3>> direction() {
  return rc::gen::weightedOneOf<std::array<T, 3>>({
      {1, integer_ratio_direction<T>()},
      {2, rc::gen::suchThat(three<T>(direction_component<T>()), moving<T>)},
  });
}

template <class T>
rc::Gen<Ray<T>> edge_ray() {
  return rc::gen::exec(
      [] { return make_ray(*three<T>(coordinate<T>()), *direction<T>(), *short_range<T>()); });
}

template <class T>
rc::Gen<Ray<T>> corner_ray() {
  return rc::gen::exec([] {
    const T t0 = static_cast<T>(*small_integer(32)) / 4;
    const double length = static_cast<double>(*any_in(0, 96)) / 4;
    return make_ray(*three<T>(integer_or_half<T>(20)), *integer_ratio_direction<T>(),
                    range_from(t0, length));
  });
}

template <class T>
rc::Gen<Ray<T>> huge_ray() {
  return rc::gen::exec(
      [] { return make_ray(*three<T>(huge_coordinate<T>()), *direction<T>(), *short_range<T>()); });
}

template <class T>
rc::Gen<Ray<T>> long_ray() {
  return rc::gen::exec([] {
    const double length =
        128 + std::ldexp(static_cast<double>(*any_in(0, std::int64_t{1} << 52)), -42);
    return make_ray(*three<T>(coordinate<T>()), *direction<T>(),
                    range_from(*start_time<T>(), length));
  });
}

template <class T>
rc::Gen<Ray<T>> point_ray() {
  return rc::gen::map(rc::gen::oneOf(corner_ray<T>(), edge_ray<T>()), [](Ray<T> ray) {
    ray.t1 = ray.t0;
    return ray;
  });
}

template <class T>
rc::Gen<Ray<T>> boundary_plane_ray() {
  const auto on_planes = rc::gen::exec([] {
    Ray<T> ray = *rc::gen::oneOf(corner_ray<T>(), edge_ray<T>());
    const int planes = *rc::gen::element(1, 2, 4, 3, 5, 6);  // a bit set: one axis, or two
    for (int a = 0; a < 3; ++a) {
      if (!(planes >> a & 1)) continue;
      ray.direction[a] = *signed_zero<T>();
      ray.origin[a] = *integer_or_half<T>(20);
    }
    return ray;
  });
  return rc::gen::suchThat(on_planes, [](const Ray<T>& ray) { return moving(ray.direction); });
}

template <class T>
rc::Gen<Ray<T>> uniform_ray() {
  return rc::gen::exec([] {
    const auto direction = rc::gen::suchThat(three<T>(uniform_value<T>(1)), moving<T>);
    const double length = std::ldexp(static_cast<double>(*any_in(0, std::int64_t{1} << 52)), -47);
    return make_ray(*three<T>(uniform_value<T>(64)), *direction,
                    range_from(*uniform_value<T>(4), length));
  });
}

template <class T>
rc::Gen<Ray<T>> far_origin_ray() {
  return rc::gen::exec([] {
    constexpr bool is_float = std::is_same_v<T, float>;
    const std::array<double, 3> target{*uniform_value<double>(64), *uniform_value<double>(64),
                                       *uniform_value<double>(64)};
    const int exponent = static_cast<int>(is_float ? *any_in(20, 30) : *any_in(50, 62));
    const T t0 = static_cast<T>(std::ldexp(1 + std::ldexp(double(*any_in(0, 1 << 30)), -30), exponent));
    return testing::far_origin_ray<T>(*direction<T>(), target, t0, static_cast<int>(*any_in(0, 3)));
  });
}

template <class T>
rc::Gen<Ray<T>> subnormal_direction_ray() {
  return rc::gen::exec([] {
    constexpr int digits = std::numeric_limits<T>::digits - 1;
    const auto component = rc::gen::weightedOneOf<T>({
        {1, signed_zero<T>()},
        {3, rc::gen::map(small_integer(std::int64_t{1} << digits), [](std::int64_t k) {
           return std::ldexp(static_cast<T>(k), -min_exponent<T>);
         })},
    });
    const auto direction = rc::gen::suchThat(three<T>(component), moving<T>);
    // t1 in [1/2, 1) times T's largest value, t0 below it or 0: t d stays a few cells.
    const T t1 = std::numeric_limits<T>::max() *
                 static_cast<T>(0.5 + std::ldexp(double(*any_in(0, 1 << 20)), -21));
    const T t0 = *rc::gen::element(T(0), t1 / 2, testing::stepped(t1, -1));
    return make_ray(*three<T>(coordinate<T>()), *direction, Range<T>{t0, t1});
  });
}

rc::Gen<Ray<double>> product_extreme_ray() {
  return rc::gen::exec([] {
    using testing::ProductRange;
    const auto range = *rc::gen::element(ProductRange::underflow, ProductRange::subnormal_direction,
                                         ProductRange::overflow);
    // e odd in (2^52, 2^54 / 3): see near_tie_ray.
    const auto e = static_cast<std::uint64_t>((std::int64_t{1} << 52) + 1 + 2 * *any_in(0, std::int64_t{1} << 49));
    Ray<double> ray = testing::near_tie_ray(range, e, *rc::gen::arbitrary<bool>(),
                                            *rc::gen::arbitrary<bool>(),
                                            static_cast<int>(*any_in(-16, 16)), *integer_or_half<double>(8));
    const int rotation = static_cast<int>(*any_in(0, 2));
    std::rotate(ray.origin.begin(), ray.origin.begin() + rotation, ray.origin.end());
    std::rotate(ray.direction.begin(), ray.direction.begin() + rotation, ray.direction.end());
    return ray;
  });
}

template <class T>
rc::Gen<Ray<T>> any_ray() {
  return rc::gen::weightedOneOf<Ray<T>>({
      {1, far_origin_ray<T>()},
      {1, subnormal_direction_ray<T>()},
      {3, edge_ray<T>()},
      {3, corner_ray<T>()},
      {2, boundary_plane_ray<T>()},
      {2, uniform_ray<T>()},
      {1, huge_ray<T>()},
      {1, long_ray<T>()},
      {1, point_ray<T>()},
  });
}

template <class T>
rc::Gen<T> offset_rounding_coordinate() {
  // In double most candidates add 1/2 exactly; tiny ones and those beside +-1/2 do not.
  const auto candidates =
      rc::gen::oneOf(decimal_value<T>(), huge_coordinate<T>(), uniform_value<T>(32),
                     tiny_component<T>(), beside_integer_or_half<T>(1));
  return rc::gen::suchThat(candidates, [](T o) { return !adds_exactly(o, T(0.5)); });
}

template <class T>
rc::Gen<Ray<T>> offset_rounding_ray() {
  return rc::gen::exec([] {
    Ray<T> ray = *any_ray<T>();
    const int axes = *rc::gen::element(1, 2, 4, 3, 5, 6, 7);  // a bit set of axes
    for (int a = 0; a < 3; ++a)
      if (axes >> a & 1) ray.origin[a] = *offset_rounding_coordinate<T>();
    return ray;
  });
}

namespace {

// The time, rounded to T, at which axis a of `ray` crosses the first boundary of `grid` at or
// beyond its (rounded) point at time t; a lattice boundary is k 2^level - h.
template <class T>
T next_crossing_time(const Ray<T>& ray, Grid grid, int a, T t) {
  const double h = grid.convention == Convention::cell ? 0.5 : 0.0;
  const double edge = std::ldexp(1.0, static_cast<int>(grid.level));
  const double o = ray.origin[a], d = ray.direction[a];
  const double block = std::floor((o + double(t) * d + h) / edge);
  const double boundary = (d > 0 ? block + 1 : block) * edge - h;
  return static_cast<T>((boundary - o) / d);
}

}  // namespace

template <class T>
rc::Gen<Ray<T>> near_end_crossing_ray(Grid grid) {
  return rc::gen::exec([grid] {
    Ray<T> ray = *any_ray<T>();
    std::array<int, 3> moving_axes{};
    int count = 0;
    for (int a = 0; a < 3; ++a)
      if (ray.direction[a] != 0) moving_axes[count++] = a;
    const auto axis = [&] { return moving_axes[*any_in(0, count - 1)]; };
    const T start = next_crossing_time(ray, grid, axis(), ray.t0);
    const T end = next_crossing_time(ray, grid, axis(), ray.t1);
    const T t0 = testing::stepped(start, static_cast<int>(*any_in(-3, 3)));
    const T t1 = testing::stepped(end, static_cast<int>(*any_in(-3, 3)));
    if (!(std::isfinite(t0) && std::isfinite(t1))) return ray;  // a crossing beyond T's range
    ray.t0 = std::min(t0, t1);
    ray.t1 = std::max(t0, t1);
    return ray;
  });
}

rc::Gen<Grid> grid() {
  const auto level = rc::gen::weightedOneOf<unsigned>({
      {3, rc::gen::just(0u)},
      {2, rc::gen::element(3u, 7u)},
      {1,
       rc::gen::map(any_in(0, max_level), [](std::int64_t l) { return static_cast<unsigned>(l); })},
  });
  return rc::gen::apply(
      [](Convention c, unsigned l) {
        return Grid{c, l};
      },
      rc::gen::element(Convention::cell, Convention::node), level);
}

#define CELLDDA_PROPS_GENERATORS(T)                                \
  template rc::Gen<T> integer_or_half<T>(int);                     \
  template rc::Gen<T> beside_integer_or_half<T>(int);              \
  template rc::Gen<T> huge_coordinate<T>();                        \
  template rc::Gen<T> uniform_value<T>(double);                    \
  template rc::Gen<T> decimal_value<T>();                          \
  template rc::Gen<T> tiny_component<T>();                         \
  template rc::Gen<T> signed_zero<T>();                            \
  template rc::Gen<T> coordinate<T>();                             \
  template rc::Gen<T> direction_component<T>();                    \
  template rc::Gen<std::array<T, 3>> integer_ratio_direction<T>(); \
  template rc::Gen<std::array<T, 3>> direction<T>();               \
  template rc::Gen<Ray<T>> edge_ray<T>();                          \
  template rc::Gen<Ray<T>> corner_ray<T>();                        \
  template rc::Gen<Ray<T>> huge_ray<T>();                          \
  template rc::Gen<Ray<T>> long_ray<T>();                          \
  template rc::Gen<Ray<T>> point_ray<T>();                         \
  template rc::Gen<Ray<T>> boundary_plane_ray<T>();                \
  template rc::Gen<Ray<T>> uniform_ray<T>();                       \
  template rc::Gen<Ray<T>> far_origin_ray<T>();                    \
  template rc::Gen<Ray<T>> subnormal_direction_ray<T>();           \
  template rc::Gen<Ray<T>> any_ray<T>();                           \
  template rc::Gen<T> offset_rounding_coordinate<T>();             \
  template rc::Gen<Ray<T>> offset_rounding_ray<T>();                \
  template rc::Gen<Ray<T>> near_end_crossing_ray<T>(Grid);
CELLDDA_PROPS_GENERATORS(float)
CELLDDA_PROPS_GENERATORS(double)
#undef CELLDDA_PROPS_GENERATORS

}  // namespace celldda::props
