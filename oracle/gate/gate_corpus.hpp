// The differential gate's corpus: a deterministic, seeded stream of rays spread over the
// categories where traversals go wrong. Ray i depends only on (seed, i), so any ray of a
// million-ray run is regenerated from its number alone and runs split across threads freely.
#pragma once

#include <array>
#include <cstdint>

#include "celldda/ray.hpp"
#include "celldda/trace_text.hpp"

namespace celldda::gate {

/// Where a ray comes from. Each category aims at one way of being wrong.
enum class Category : std::uint8_t {
  uniform,            ///< random origin, direction and range: the ordinary case
  half_integer,       ///< origins on the 1/2 lattice: on cell boundaries
  integer,            ///< origins on integers: on node boundaries
  near_boundary,      ///< a few ulps either side of integers and half-integers (nextafter)
  lattice_direction,  ///< small-integer directions through edges and corners, mixed signs
  huge_coordinate,    ///< |o| from 2^20 to 2^30, where a float's ulp reaches 1 and more
  tiny_direction,     ///< direction components down to the smallest subnormal
  long_ray,           ///< 10^3 to 10^5 entries: drift, and the cost of the exact path
  boundary_plane,     ///< lying in a boundary plane (d = ±0 on that axis)
  degenerate,         ///< t0 == t1, and -0.0 components
  invalid,            ///< NaN, inf, zero direction, t0 > t1, indices beyond int32
  far_origin,         ///< |o| up to 2^60 (2^30 in float) brought back by t0, t1 near 2^60
  subnormal_direction,///< subnormal direction components over t near the largest value
  product_extremes,   ///< double near-ties whose cross products underflow or overflow
  case_file,          ///< a kept hard case (oracle/cases), in every grid and precision
};
inline constexpr int category_count = 15;

/// The name of a category in tables and reports.
const char* category_name(Category category);

/// One corpus ray: its values (read in `precision`: a float ray holds floats), the grid it
/// is traced at, and its category.
struct CorpusRay {
  std::array<double, 8> values{};
  Grid grid;
  text::Precision precision = text::Precision::float64;
  Category category = Category::uniform;
};

/// Ray `index` of the corpus with `seed`.
CorpusRay corpus_ray(std::uint64_t seed, std::uint64_t index);

}  // namespace celldda::gate
