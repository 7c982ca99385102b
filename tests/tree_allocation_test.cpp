// Zero heap allocations per ray in the tree queries. Global operator new is replaced by a
// counting one; a seeded random tree held in sets is built (its set-up allocates), then every
// query (the zero crossing too, over the same tree with values) runs over seeded random rays in both conventions and precisions inside the counted
// window with sinks that allocate nothing: any allocation there fails the test. A plain main,
// so that no test framework allocates inside the window.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "celldda/tree/tree_queries.hpp"
#include "celldda/tree/zero_crossing.hpp"
#include "support/random_tree.hpp"
#include "support/set_tree.hpp"

namespace {
std::uint64_t allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  ++allocations;
  void* p = std::malloc(size ? size : 1);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace celldda;

// The set tree with values: a sign pattern of the coordinates (flips every 4 voxels), so that
// the zero crossing finds crossings on most rays.
struct ValuedSetTree : testing::SetTree<3> {
  using SetTree::SetTree;
  using Value = float;
  Value value(int, Handle, const Index3& ijk) const { return ((ijk[0] ^ ijk[1] ^ ijk[2]) & 4) != 0 ? 1.0f : -1.0f; }
};

template <class T>
bool check(const ValuedSetTree& tree, const std::vector<Ray<T>>& rays, Convention convention) {
  std::uint64_t active = 0, spans = 0, nodes = 0, firsts = 0, crossings = 0;
  const std::uint64_t before = allocations;
  for (const Ray<T>& ray : rays) {
    tree::for_each_active(tree, ray, convention, tree::Tiles::expanded, [&](const tree::ActiveEntry<T>&) {
      ++active;
      return true;
    });
    tree::for_each_span(tree, ray, convention, [&](const tree::Span<T>&) {
      ++spans;
      return true;
    });
    tree::for_each_node(tree, ray, convention, [&](const tree::NodeVisit<T>&) {
      ++nodes;
      return true;
    });
    firsts += tree::first_active(tree, ray, convention).has_value();
    crossings += tree::first_zero_crossing(tree, ray, convention).outcome == tree::CrossingOutcome::found;
  }
  const std::uint64_t counted = allocations - before;
  const bool ok = counted == 0 && active > 0 && spans > 0 && nodes > 0 && firsts > 0 && crossings > 0;
  std::printf("%s %s: %llu active, %llu spans, %llu nodes, %llu firsts, %llu crossings, %llu allocations%s\n",
              convention == Convention::cell ? "cell" : "node", sizeof(T) == 4 ? "float " : "double",
              static_cast<unsigned long long>(active), static_cast<unsigned long long>(spans),
              static_cast<unsigned long long>(nodes), static_cast<unsigned long long>(firsts),
              static_cast<unsigned long long>(crossings),
              static_cast<unsigned long long>(counted), ok ? "" : "  FAILED");
  return ok;
}

}  // namespace

int main() {
  const std::uint64_t seed = 5150;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const auto recipe = testing::random_tree<3>(random, 3, 150, 3, 3, std::array<int, 3>{40, 20, 8},
                                              [](auto& r) {
                                                std::uniform_int_distribution<int> offset(-300, 300);
                                                return Index3{offset(r), offset(r), offset(r)};
                                              });
  ValuedSetTree tree({12, 7, 3});
  for (const Index3& v : recipe.voxels) tree.add_voxel(v);
  for (const auto& [k, v] : recipe.tiles) tree.add_tile(k, v);
  std::vector<Ray<double>> rays_d;
  std::vector<Ray<float>> rays_f;
  for (int i = 0; i < 500; ++i) {
    rays_d.push_back(testing::aimed_ray<double>(random, recipe, 3));
    rays_f.push_back(testing::aimed_ray<float>(random, recipe, 3));
  }
  bool ok = true;
  for (Convention convention : {Convention::cell, Convention::node}) {
    ok = check(tree, rays_d, convention) && ok;
    ok = check(tree, rays_f, convention) && ok;
  }
  std::puts(ok ? "tree allocation test: no heap allocation in any query" : "tree allocation test: FAILED");
  return ok ? 0 : 1;
}
