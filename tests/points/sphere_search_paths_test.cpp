// The entry rounding's search (sphere_hit.hpp), every path forced. sphere_entry starts the
// search at its Newton-polished estimate, which lands on the rounded entry (a midpoint entry
// rounds to the even neighbour there, by the step's own rounding), so the moves from an odd
// neighbour and the bisection's ties are never reached from it. Here the search starts
// elsewhere (round_entry_from), and the bisection runs on its own (bisect_entry), on entries
// that are doubles, midpoints between doubles (ties both ways) and just off midpoints; every
// answer against the hand value and the CORE reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "celldda/points/sphere_hit.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"

namespace celldda::points {
namespace {

const Ray<double> along_x{{0, 0, 0}, {1, 0, 0}, 0, 10};
const Ray<double> back_along_x{{0, 0, 0}, {1, 0, 0}, -10, -1};

struct SearchCase {
  const char* why;
  const Ray<double>& ray;
  Sphere sphere;
  double rounded;  // RN(r1), by hand
};

// Entries on the ray along x from 0: r1 = c - r.
const SearchCase cases[] = {
    {"r1 = 4, a double", along_x, {{5, 0, 0}, 1}, 4},
    {"r1 = 4 + 2^-51, the midpoint above even 4", along_x, {{6, 0, 0}, 2 - 0x1p-51}, 4},
    {"r1 = 4 + 3 2^-51, the midpoint above odd 4 + 2^-50", along_x, {{6, 0, 0}, 2 - 3 * 0x1p-51},
     4 + 0x1p-49},
    {"r1 = 4 + 3 2^-52, just above the midpoint above 4", along_x, {{6, 0, 0}, 2 - 3 * 0x1p-52},
     4 + 0x1p-50},
    {"r1 = 4 + 2^-52, just below that midpoint", along_x, {{6, 0, 0}, 2 - 0x1p-52}, 4},
    {"r1 = -8 + 2^-51, the midpoint above even -8, before 0", back_along_x,
     {{-6, 0, 0}, 2 - 0x1p-51}, -8},
    {"r1 = -8 + 3 2^-51, the midpoint above odd -8 + 2^-50, before 0", back_along_x,
     {{-6, 0, 0}, 2 - 3 * 0x1p-51}, -8 + 0x1p-49},
};

// The interval round_entry searches: [t0, t1] cut at root_floor on the entry's side of 0.
double search_lo(const SearchCase& c) {
  return c.ray.t0 >= 0 ? std::max(c.ray.t0, detail::root_floor) : c.ray.t0;
}
double search_hi(const SearchCase& c) {
  return c.ray.t0 >= 0 ? c.ray.t1 : std::min(c.ray.t1, -detail::root_floor);
}

void expect_answer(const SearchCase& c, double got, const char* how) {
  EXPECT_EQ(got, c.rounded) << how << ": " << std::hexfloat << got;
  EXPECT_TRUE(oracle::points::is_rounded_entry_time(c.ray, {c.sphere.center, c.sphere.radius}, got))
      << how;
}

TEST(SphereSearchPaths, TheEstimateFindsEveryCase) {
  for (const SearchCase& c : cases) {
    SCOPED_TRACE(c.why);
    SphereCounts counts;
    const SphereEntry e = sphere_entry(c.ray, c.sphere, &counts);
    ASSERT_TRUE(e.hit && !e.inside_at_t0);
    expect_answer(c, e.t, "sphere_entry");
    EXPECT_EQ(counts.rounding_searches, 0u);
  }
}

// Starts one and two doubles either side of the answer, and on the odd neighbour of a midpoint
// entry (then the tie is seen from above or below the start).
TEST(SphereSearchPaths, NearbyStartsMoveToTheAnswer) {
  for (const SearchCase& c : cases) {
    SCOPED_TRACE(c.why);
    const detail::Query q{c.ray, c.sphere};
    double below = c.rounded, above = c.rounded;
    for (int step = 0; step <= 2; ++step) {
      SphereCounts counts;
      expect_answer(c, detail::round_entry_from(q, search_lo(c), search_hi(c), below, &counts),
                    "from below");
      expect_answer(c, detail::round_entry_from(q, search_lo(c), search_hi(c), above, &counts),
                    "from above");
      EXPECT_EQ(counts.rounding_searches, 0u);
      below = exact::next_down(below);
      above = exact::next_up(above);
    }
  }
}

// Starts that three moves do not bring to the answer: the bisection decides.
TEST(SphereSearchPaths, FarStartsFallBackToTheBisection) {
  for (const SearchCase& c : cases) {
    SCOPED_TRACE(c.why);
    const detail::Query q{c.ray, c.sphere};
    for (const double start : {search_lo(c), search_hi(c)}) {
      SphereCounts counts;
      expect_answer(c, detail::round_entry_from(q, search_lo(c), search_hi(c), start, &counts),
                    "far start");
      EXPECT_EQ(counts.rounding_searches, 1u);
    }
  }
}

// The bisection alone, over the whole interval and from an interval that starts at r1 itself.
TEST(SphereSearchPaths, TheBisectionDecidesEveryCase) {
  for (const SearchCase& c : cases) {
    SCOPED_TRACE(c.why);
    const detail::Query q{c.ray, c.sphere};
    expect_answer(c, detail::bisect_entry(q, search_lo(c), search_hi(c), nullptr), "bisection");
  }
  const SearchCase& on_a_double = cases[0];
  const detail::Query q{on_a_double.ray, on_a_double.sphere};
  EXPECT_EQ(detail::bisect_entry(q, 4, 10, nullptr), 4.0);  // r1 == lo
}

}  // namespace
}  // namespace celldda::points
