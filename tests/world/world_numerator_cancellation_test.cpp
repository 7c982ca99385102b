// The world numerator N = (T - o) + s m (celldda/world/world_exact.hpp) when its high parts
// cancel exactly. A translation T = -RN(s m) puts boundary m within a rounding of world 0, and
// an origin o there, tiny beside T, makes T - o inexact: RN(T - o) = T = -RN(s m), so N is the
// sum of the two low parts, lo(T - o) = -o and lo(s m), and that sum itself needs two doubles
// when their bits do not line up. The pair sum (add_pairs) must keep the low part of that sum:
// dropped, N is off by up to u |N|, and the filter in round_crossing proves a wrong rounding of
// N / d. In the other world tests T - o is exact, so that low part is zero.
//
// Seeded cases: round_crossing (the filter, then the search) and round_crossing_exactly (the
// search alone) against the oracle's rounding of the exact rational N / d; then the traversal
// through such a boundary against the oracle's world traversal.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>

#include <CGAL/Exact_rational.h>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/path_counts.hpp"
#include "celldda/world/world_exact.hpp"
#include "celldda_oracle/rounding.hpp"
#include "world/world_support.hpp"

namespace celldda {
namespace {

using testing::differs_from_oracle;
using testing::world_list;

// One axis whose boundary m has T = -p.hi for p = s m split exactly (p.lo != 0), and an origin
// o = -f p.lo (f in [0.3, 1], so that |o| <= |p.lo| <= ulp(T) / 2 and o, p.lo have the same
// exponent or neighbours and opposite signs: p.lo - o needs a 54th bit about half the time). The
// direction has N's sign, so the crossing lies ahead, at t near 1e-17 |s|.
struct CancellingAxis {
  double scale, m, translation, origin, direction;

  world::WorldAxis axis() const { return world::WorldAxis::of(origin, direction, translation, scale); }

  // Whether this case is the one described above: T - o rounds to -p.hi (not when |o| is half
  // an ulp of T and the tie goes away from T) and the sum of the low parts is not a double.
  bool cancels_to_two_low_parts() const {
    const exact::TwoTerm p = exact::two_product(scale, m);
    const world::WorldAxis a = axis();
    return a.offset.hi == -p.hi && exact::two_sum(a.offset.lo, p.lo).lo != 0;
  }
};

CancellingAxis cancelling_axis(std::mt19937_64& random, double h) {
  std::uniform_real_distribution<double> scale(0.05, 20), factor(0.3, 1), speed(0.5, 2);
  std::uniform_int_distribution<int> index(-40, 40), sign(0, 1);
  for (;;) {
    const double s = scale(random) * (sign(random) ? 1 : -1), m = index(random) - h;
    const exact::TwoTerm p = exact::two_product(s, m);
    if (p.lo == 0) continue;
    return {s, m, -p.hi, -factor(random) * p.lo, std::copysign(speed(random), p.lo)};
  }
}

// RN(N / d) from the exact rationals.
double oracle_crossing(const CancellingAxis& c) {
  using Q = CGAL::Exact_rational;
  return oracle::round_to_double((Q(c.translation) - Q(c.origin) + Q(c.scale) * Q(c.m)) /
                                 Q(c.direction));
}

TEST(WorldNumeratorCancellation, CrossingTimesAreCorrectlyRounded) {
  const std::uint64_t seed = 20261216;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const int cases = 2000;
  int cancelling = 0;
  exact::PathCounts counts;
  for (int i = 0; i < cases; ++i) {
    const CancellingAxis c = cancelling_axis(random, i % 2 ? 0.5 : 0.0);
    cancelling += c.cancels_to_two_low_parts();
    const double expected = oracle_crossing(c);
    const double filtered = world::round_crossing<double>(c.axis(), c.m, 1 / c.direction, counts);
    const double searched = world::round_crossing_exactly<double>(c.axis(), c.m);
    ASSERT_TRUE(filtered == expected && searched == expected)
        << std::hexfloat << "o " << c.origin << " d " << c.direction << " T " << c.translation
        << " s " << c.scale << " m " << c.m << ": round_crossing " << filtered
        << ", round_crossing_exactly " << searched << ", oracle " << expected;
  }
  // The generator makes the case it is for, and the filter (where the pair sum matters)
  // answers most of them: N is accurate to 3.01 u^2 |N|, far inside its margin.
  EXPECT_GT(cancelling, cases / 4);
  EXPECT_EQ(counts.roundings, static_cast<std::uint64_t>(cases));
  EXPECT_LT(counts.rounding_fallbacks, counts.roundings / 100);
}

// The same boundaries met by a traversal: the axis above beside random axes from random_map,
// t in [0, 1], both conventions (m a half-integer for cells, an integer for nodes).
TEST(WorldNumeratorCancellation, TraversalThroughTheBoundaryMatchesTheOracle) {
  const std::uint64_t seed = 20261217;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> axis_of(0, 2);
  int cancelling = 0;
  for (int i = 0; i < 300; ++i) {
    const Convention convention = i % 2 ? Convention::cell : Convention::node;
    const CancellingAxis c = cancelling_axis(random, convention == Convention::cell ? 0.5 : 0.0);
    cancelling += c.cancels_to_two_low_parts();
    const world::AxisMap others = testing::random_map(random);
    Ray<double> ray = testing::random_world_ray<double>(random, others);
    std::array<double, 3> translation = others.translation(), scale = others.scale();
    const int a = axis_of(random);
    translation[a] = c.translation;
    scale[a] = c.scale;
    ray.origin[a] = c.origin;
    ray.direction[a] = c.direction;
    ray.t0 = 0;
    ray.t1 = 1;
    const world::AxisMap map = testing::axis_map(translation, scale);
    const Grid grid{convention, 0};
    const auto list = world_list(ray, map, grid);
    ASSERT_EQ(differs_from_oracle(list, ray, map, grid), "");
    ASSERT_FALSE(list.entries.empty());
  }
  EXPECT_GT(cancelling, 300 / 4);
}

}  // namespace
}  // namespace celldda
