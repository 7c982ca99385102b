// The seed's offset identity (contract section 3): the cell traversal of (o, d) is the node
// traversal of (o + 1/2, d) where o + 1/2 is exact in the ray's precision; and where it
// rounds, the library's cell traversal does not follow the rounded offset but still equals
// the oracle's.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "exactness.hpp"
#include "generators.hpp"
#include "grids.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

template <class T>
bool offset_is_exact(const Ray<T>& ray) {
  for (T o : ray.origin)
    if (!adds_exactly(o, T(0.5))) return false;
  return true;
}

// The origin + 1/2 in T, rounded where it rounds: the seed recipe's node ray.
template <class T>
Ray<T> offset_ray(Ray<T> ray) {
  for (T& o : ray.origin) o += T(0.5);
  return ray;
}

template <class T>
void cell_traversal_is_node_traversal_of_exact_offset() {
  const Ray<T> ray = *any_ray<T>();
  RC_PRE(offset_is_exact(ray));
  for (unsigned level : {0u, 3u, 7u}) {
    const Grid cells{Convention::cell, level}, nodes{Convention::node, level};
    require_no_problem(cells, first_difference(library_list(ray, cells, Mode::exact),
                                               library_list(offset_ray(ray), nodes, Mode::exact)));
  }
}

template <class T>
void cell_traversal_ignores_rounded_offset() {
  const Ray<T> ray = *offset_rounding_ray<T>();
  bool recipe_breaks = false;
  for (unsigned level : {0u, 3u, 7u}) {
    const Grid cells{Convention::cell, level}, nodes{Convention::node, level};
    const List<T> expected = oracle_list(ray, cells);
    require_no_problem(cells, first_difference(library_list(ray, cells, Mode::exact), expected));
    recipe_breaks =
        recipe_breaks ||
        !first_difference(library_list(offset_ray(ray), nodes, Mode::exact), expected).empty();
  }
  RC_CLASSIFY(recipe_breaks, "the node traversal of the rounded offset differs");
}

RC_GTEST_PROP(OffsetIdentity, ExactOffsetDouble, ()) {
  cell_traversal_is_node_traversal_of_exact_offset<double>();
}
RC_GTEST_PROP(OffsetIdentity, ExactOffsetFloat, ()) {
  cell_traversal_is_node_traversal_of_exact_offset<float>();
}
RC_GTEST_PROP(OffsetIdentity, RoundedOffsetDouble, ()) {
  cell_traversal_ignores_rounded_offset<double>();
}
RC_GTEST_PROP(OffsetIdentity, RoundedOffsetFloat, ()) {
  cell_traversal_ignores_rounded_offset<float>();
}

}  // namespace
}  // namespace celldda::props
