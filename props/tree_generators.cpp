#include "tree_generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "generators.hpp"

namespace celldda::props {
namespace {

constexpr std::int64_t int32_low = std::numeric_limits<std::int32_t>::min();
constexpr std::int64_t int32_high = std::numeric_limits<std::int32_t>::max();

// Any integer in [low, high] whatever RapidCheck's size, shrinking toward low (generators.cpp
// draws its own so).
rc::Gen<std::int64_t> any_in(std::int64_t low, std::int64_t high) {
  return rc::gen::resize(rc::kNominalSize, rc::gen::inRange<std::int64_t>(low, high + 1));
}

std::int32_t clamped(std::int64_t v) {
  return static_cast<std::int32_t>(std::clamp(v, int32_low, int32_high));
}

// A point within `radius` of `centre` on every axis, shrinking toward the centre.
Index3 near(const Index3& centre, std::int64_t radius) {
  Index3 v{};
  for (int a = 0; a < 3; ++a) v[a] = clamped(centre[a] + *small_integer(radius));
  return v;
}

// The box a ray is aimed at: a voxel, or a block of edge 2^log2 (a leaf, a tile, a node),
// as its lower corner and edge in voxels.
struct Target {
  std::array<double, 3> lower;
  double edge;
};

Target block_target(const Index3& v, unsigned log2, double h) {
  const double edge = std::ldexp(1.0, static_cast<int>(log2));
  Target target{{}, edge};
  for (int a = 0; a < 3; ++a) target.lower[a] = std::floor(v[a] / edge) * edge - h;
  return target;
}

// A point of a target: on each axis its lower face, upper face, middle, a quarter in, or
// sixteenths anywhere across (exact in double: below 2^32 with 4 fraction bits).
std::array<double, 3> point_of(const Target& target) {
  std::array<double, 3> p{};
  for (int a = 0; a < 3; ++a) {
    const double fraction = *rc::gen::weightedOneOf<double>({
        {3, rc::gen::element(0.0, 1.0)},
        {1, rc::gen::element(0.5, 0.25)},
        {2, rc::gen::map(any_in(0, 16), [](std::int64_t k) { return static_cast<double>(k) / 16; })},
    });
    p[a] = target.lower[a] + fraction * target.edge;
  }
  return p;
}

// A point of some voxel of the tree (most often: the rays should meet active voxels), of a
// block holding one (its leaf, node or top block), or of a tile attempt (cell
// boundaries at half-integers, node boundaries at integers).
std::array<double, 3> point_in(const TreeCase& tree_case, Convention convention) {
  const double h = convention == Convention::cell ? 0.5 : 0.0;
  const auto pick = [](std::size_t n) {
    return static_cast<std::size_t>(*any_in(0, static_cast<std::int64_t>(n) - 1));
  };
  const Index3& voxel = tree_case.voxels[pick(tree_case.voxels.size())];
  const int choice = tree_case.tiles.empty() ? *rc::gen::weightedElement<int>({{4, 0}, {1, 1}})
                                             : *rc::gen::weightedElement<int>({{4, 0}, {1, 1}, {2, 2}});
  if (choice == 0) return point_of(block_target(voxel, 0, h));
  if (choice == 1) return point_of(block_target(voxel, tree_case.log2[*any_in(0, 2)], h));
  const auto& [k, v] = tree_case.tiles[pick(tree_case.tiles.size())];
  return point_of(block_target(v, tree_case.log2[k], h));
}

// A small offset for an origin: none, quarters, or sixteenths up to 8 voxels.
double jitter() {
  return *rc::gen::weightedOneOf<double>({
      {2, rc::gen::just(0.0)},
      {2, rc::gen::map(small_integer(16), [](std::int64_t k) { return static_cast<double>(k) / 4; })},
      {1, rc::gen::map(small_integer(128), [](std::int64_t k) { return static_cast<double>(k) / 16; })},
  });
}

template <class T>
T start() {
  return *rc::gen::weightedOneOf<T>({
      {4, rc::gen::just(T(0))},
      {1, rc::gen::just(-std::numeric_limits<T>::infinity())},
      {1, rc::gen::map(small_integer(8), [](std::int64_t k) { return static_cast<T>(k) / 4; })},
  });
}

// An end at or after t0: the aimed point (1), past it, t0 itself (a finite t0: an end at -inf
// is no ray, contract section 9) or +inf.
template <class T>
T end_after(T t0) {
  const T end = *rc::gen::weightedOneOf<T>({
      {3, rc::gen::just(T(1))},
      {1, rc::gen::map(any_in(4, 64), [](std::int64_t k) { return static_cast<T>(k) / 4; })},
      {1, rc::gen::just(std::isinf(t0) ? T(0) : t0)},
      {2, rc::gen::just(std::numeric_limits<T>::infinity())},
  });
  return std::max(end, t0);
}

template <class T>
bool moving(const std::array<T, 3>& d) {
  return d[0] != 0 || d[1] != 0 || d[2] != 0;
}

// From a point toward another: origin and direction rounded to T; t = 1 is the aimed point
// when both round exactly.
template <class T>
Ray<T> aimed(const std::array<double, 3>& from, const std::array<double, 3>& to) {
  Ray<T> ray;
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = static_cast<T>(from[a]);
    ray.direction[a] = static_cast<T>(to[a] - static_cast<double>(ray.origin[a]));
  }
  if (!moving(ray.direction)) ray.direction[0] = 1;
  ray.t0 = start<T>();
  ray.t1 = end_after(ray.t0);
  return ray;
}

template <class T>
Ray<T> aimed_ray(const TreeCase& tree_case, Convention convention) {
  std::array<double, 3> from = point_in(tree_case, convention);
  for (double& x : from) x += jitter();
  return aimed<T>(from, point_in(tree_case, convention));
}

// An end one top-level block of t after t0 or none (+inf); never before t0.
template <class T>
T block_end_after(const TreeCase& tree_case, T t0) {
  return std::max(*rc::gen::element(static_cast<T>(1 << tree_case.log2[0]),
                                    std::numeric_limits<T>::infinity()),
                  t0);
}

// Along one or two axes, the others +-0: from a corner, along a face or an edge.
template <class T>
Ray<T> axis_parallel_ray(const TreeCase& tree_case, Convention convention) {
  const std::array<double, 3> from = point_in(tree_case, convention);
  const int axes = *rc::gen::element(1, 2, 4, 3, 5, 6);  // a bit set: one axis, or two
  Ray<T> ray;
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = static_cast<T>(from[a]);
    ray.direction[a] = axes >> a & 1
                           ? static_cast<T>(*small_integer(3) * 2 + 1) / *rc::gen::element(T(1), T(4))
                           : *rc::gen::element(T(0), T(-0.0));
  }
  ray.t0 = start<T>();
  ray.t1 = block_end_after(tree_case, ray.t0);
  return ray;
}

// From a point of the tree in any of the property generators' directions.
template <class T>
Ray<T> random_direction_ray(const TreeCase& tree_case, Convention convention) {
  const std::array<double, 3> from = point_in(tree_case, convention);
  Ray<T> ray;
  for (int a = 0; a < 3; ++a) ray.origin[a] = static_cast<T>(from[a] + jitter());
  ray.direction = *direction<T>();
  ray.t0 = start<T>();
  ray.t1 = block_end_after(tree_case, ray.t0);
  return ray;
}

// From far outside a point of the tree, moving away from it: mostly misses.
template <class T>
Ray<T> away_ray(const TreeCase& tree_case, Convention convention) {
  const std::array<double, 3> at = point_in(tree_case, convention);
  std::array<double, 3> from = at;
  const double distance = std::ldexp(1.0, static_cast<int>(tree_case.log2[0]) + 2);
  for (int a = 0; a < 3; ++a) from[a] += static_cast<double>(*small_integer(2)) * distance;
  Ray<T> ray = aimed<T>(from, at);
  for (T& d : ray.direction) d = -d;
  ray.t0 = 0;
  ray.t1 = std::numeric_limits<T>::infinity();
  return ray;
}

}  // namespace

testing::SetTree<3> build(const TreeCase& tree_case) {
  testing::SetTree<3> tree(tree_case.log2);
  for (const Index3& v : tree_case.voxels) tree.add_voxel(v);
  for (const auto& [k, v] : tree_case.tiles) tree.add_tile(k, v);
  return tree;
}

void showValue(const TreeCase& tree_case, std::ostream& os) {
  const testing::SetTree<3> tree = build(tree_case);
  os << "block log2 " << tree_case.log2[0] << "-" << tree_case.log2[1] << "-" << tree_case.log2[2]
     << "\n  active voxels:";
  for (const Index3& v : tree_case.voxels) os << " (" << v[0] << " " << v[1] << " " << v[2] << ")";
  os << "\n  active tiles (level k: origin, edge):";
  for (int k = 0; k < 3; ++k)
    for (const Index3& b : tree.tiles(k))
      os << " " << k << ": (" << b[0] << " " << b[1] << " " << b[2] << ") " << (1u << tree_case.log2[k]);
}

rc::Gen<std::array<unsigned, 3>> block_sizes() {
  return rc::gen::weightedOneOf<std::array<unsigned, 3>>({
      {2, rc::gen::element(std::array<unsigned, 3>{12, 7, 3}, std::array<unsigned, 3>{4, 2, 1},
                           std::array<unsigned, 3>{5, 3, 1})},
      {1, rc::gen::exec([] {
         const auto leaf = static_cast<unsigned>(*any_in(1, 3));
         const auto node = leaf + static_cast<unsigned>(*any_in(1, 4));
         return std::array<unsigned, 3>{node + static_cast<unsigned>(*any_in(1, 5)), node, leaf};
       })},
  });
}

rc::Gen<TreeCase> small_tree() {
  return rc::gen::exec([] {
    TreeCase tree_case;
    tree_case.log2 = *block_sizes();
    const unsigned top = tree_case.log2[0];
    // Where the tree lies: near the origin, at negative coordinates, against either end.
    const std::int64_t anchor = *rc::gen::element(std::int64_t{0}, -(std::int64_t{1} << 20) - 3,
                                                  int32_high, int32_low);
    const int spread = static_cast<int>(*any_in(0, 10));  // clusters up to 2^spread top blocks apart
    std::vector<Index3> centres;
    for (std::int64_t c = *any_in(1, 3); c > 0; --c)
      centres.push_back(near({clamped(anchor), clamped(anchor), clamped(anchor)},
                             std::int64_t{1} << (top + spread)));
    for (const Index3& centre : centres)
      for (std::int64_t n = *any_in(1, 5); n > 0; --n)
        tree_case.voxels.push_back(near(centre, std::int64_t{2} << tree_case.log2[2]));
    for (int k = 0; k < 3; ++k)
      for (std::int64_t n = *any_in(0, 2); n > 0; --n) {
        const Index3& centre = centres[*any_in(0, static_cast<std::int64_t>(centres.size()) - 1)];
        tree_case.tiles.push_back({k, near(centre, std::int64_t{2} << tree_case.log2[k])});
      }
    return tree_case;
  });
}

template <class T>
rc::Gen<Ray<T>> tree_ray(const TreeCase& tree_case, Convention convention) {
  return rc::gen::exec([tree_case, convention] {
    switch (*rc::gen::weightedElement<int>({{6, 0}, {2, 1}, {1, 2}, {1, 3}})) {
      case 0: return aimed_ray<T>(tree_case, convention);
      case 1: return axis_parallel_ray<T>(tree_case, convention);
      case 2: return random_direction_ray<T>(tree_case, convention);
      default: return away_ray<T>(tree_case, convention);
    }
  });
}

template rc::Gen<Ray<float>> tree_ray<float>(const TreeCase&, Convention);
template rc::Gen<Ray<double>> tree_ray<double>(const TreeCase&, Convention);

}  // namespace celldda::props
