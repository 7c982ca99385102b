// The filter serves almost every decision on ordinary rays and balls, and the exact fallback
// runs where it must (tangent rays, entries on midpoints, ties): the counts of SphereCounts,
// on seeded random queries that the CORE reference also checks.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "celldda/points/sphere_hit.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"

namespace celldda::points {
namespace {

constexpr std::uint64_t seed = 20261216;
constexpr int queries = 20000;
constexpr int checked_by_reference = 400;  // CORE is slow; a prefix of the queries

// A ball of radius 0.05 to 4 voxels centred in [-16, 16]^3, and a ray from a point in
// [-40, 40]^3 through a point of the cube of half-edge r about the centre: the line passes
// within r of the centre in most cases (pi / 4 of them for an axis-parallel ray).
struct RandomQuery {
  Ray<double> ray;
  Sphere sphere;
};

RandomQuery random_query(std::mt19937_64& random) {
  std::uniform_real_distribution<double> centre(-16, 16), start(-40, 40), radius(0.05, 4),
      aim(-1, 1);
  RandomQuery q;
  q.sphere = {{centre(random), centre(random), centre(random)}, radius(random)};
  for (int a = 0; a < 3; ++a) {
    q.ray.origin[a] = start(random);
    q.ray.direction[a] = q.sphere.center[a] + aim(random) * q.sphere.radius - q.ray.origin[a];
  }
  q.ray.t0 = 0;
  q.ray.t1 = 2;
  return q;
}

TEST(SphereFilterShare, TheFilterDecidesAlmostEveryRandomQuery) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  SphereCounts counts;
  std::vector<RandomQuery> hits;
  std::vector<SphereEntry> entries;
  for (int i = 0; i < queries; ++i) {
    const RandomQuery q = random_query(random);
    const SphereEntry e = sphere_entry(q.ray, q.sphere, &counts);
    ASSERT_EQ(e.error, SphereError::none);
    if (i < checked_by_reference) {
      const oracle::points::Ball b{q.sphere.center, q.sphere.radius};
      ASSERT_EQ(e.hit, oracle::points::ball_meets_segment(q.ray, b)) << "query " << i;
      if (e.hit) {
        ASSERT_TRUE(oracle::points::is_rounded_entry_time(q.ray, b, e.t)) << "query " << i;
      }
    }
    if (e.hit && !e.inside_at_t0) {
      hits.push_back(q);
      entries.push_back(e);
    }
  }
  std::printf("sign tests %llu, decided in plain double %llu, fallbacks %llu; roundings %llu, "
              "searches %llu; midpoints placed %llu, by a direct evaluation %llu\n",
              static_cast<unsigned long long>(counts.sign_tests),
              static_cast<unsigned long long>(counts.sign_plain),
              static_cast<unsigned long long>(counts.sign_fallbacks),
              static_cast<unsigned long long>(counts.roundings),
              static_cast<unsigned long long>(counts.rounding_searches),
              static_cast<unsigned long long>(counts.entry_sides),
              static_cast<unsigned long long>(counts.entry_side_fallbacks));
  // Each rounding places the two midpoints beside its answer at least; the Taylor form about
  // the estimate places them, in plain double from f, g and A evaluated once in double-double,
  // and almost never needs the direct evaluation.
  EXPECT_GE(counts.entry_sides, 2 * counts.roundings);
  EXPECT_LE(counts.entry_side_fallbacks * 1000, counts.entry_sides);
  // A quarter or more of the queries enter their ball after t0: the rounding is exercised.
  EXPECT_GT(counts.roundings, static_cast<std::uint64_t>(queries / 4));
  // Random doubles put no decision within the filter's bound (about 2^-100 relative) of zero
  // and no entry within it of a midpoint: the shares below allow a thousandth.
  EXPECT_LE(counts.sign_fallbacks * 1000, counts.sign_tests);
  EXPECT_LE(counts.rounding_searches * 1000, counts.roundings);
  // Plain double decides most signs away from an entry (at t0, t1, and D); the signs beside
  // an entry are the Taylor form's (above), counted apart.
  EXPECT_GE(counts.sign_plain * 2, counts.sign_tests);

  // Orders on one ray: a second ball about a point of the ray, so that the ray hits it too;
  // its entry and the first one differ after rounding except by a rare chance.
  SphereCounts order_counts;
  std::uniform_real_distribution<double> along(0, 2), offset(-0.5, 0.5), radius(0.05, 4);
  int compared = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const Ray<double>& ray = hits[i].ray;
    Sphere other{{}, radius(random)};
    const double tau = along(random);
    for (int a = 0; a < 3; ++a)
      other.center[a] = ray.origin[a] + tau * ray.direction[a] + offset(random) * other.radius;
    const SphereEntry e = sphere_entry(ray, other, &order_counts);
    ASSERT_TRUE(e.hit);  // the centre's offset from the ray is below its radius
    if (e.inside_at_t0) continue;
    const int order = compare_entries(ray, hits[i].sphere, entries[i], other, e, &order_counts);
    if (entries[i].t != e.t) {
      EXPECT_EQ(order, entries[i].t < e.t ? -1 : 1);
    } else {
      EXPECT_EQ(order, oracle::points::compare_entry_times(
                           ray, {hits[i].sphere.center, hits[i].sphere.radius},
                           {other.center, other.radius}));
    }
    ++compared;
  }
  EXPECT_GT(compared, queries / 10);
  EXPECT_LE(order_counts.order_algebraic * 1000, order_counts.orders);
}

// The plain double filter (exact/bounded_double.hpp) against exact expansions, on f and g at
// t0, t1, the entry and the midpoints beside it, and on D: wherever it decides, its sign is
// the exact one. Near the entry it must mostly decline (f is near zero there).
TEST(SphereFilterShare, PlainDoubleSignsAreExactWhereTheyDecide) {
  constexpr std::uint64_t plain_seed = 20261221;
  std::printf("seed %llu\n", static_cast<unsigned long long>(plain_seed));
  std::mt19937_64 random(plain_seed);
  int decided = 0, declined = 0;
  const auto check = [&](const char* what, int i, double x, double h, int plain, int truth) {
    if (plain == exact::BoundedDouble::undecided) {
      ++declined;
      return;
    }
    ++decided;
    EXPECT_EQ(plain, truth) << what << " of query " << i << std::hexfloat << " at " << x << " + "
                            << h;
  };
  for (int i = 0; i < queries / 4; ++i) {
    const RandomQuery r = random_query(random);
    const detail::Query q{r.ray, r.sphere};
    const SphereEntry e = sphere_entry(r.ray, r.sphere);
    std::vector<std::array<double, 2>> times{{r.ray.t0, 0}, {r.ray.t1, 0}};
    if (e.hit) {
      const double down = std::nextafter(e.t, -1.0), up = std::nextafter(e.t, 3.0);
      times.push_back({e.t, 0});
      times.push_back({e.t, (down - e.t) / 2});
      times.push_back({e.t, (up - e.t) / 2});
    }
    for (const auto& [x, h] : times) {
      check("f", i, x, h, detail::excess(q, exact::BoundedDouble(x, h)).sign(),
            detail::excess(q, exact::Expansion(x, h)).sign());
      check("g", i, x, h, detail::slope(q, exact::BoundedDouble(x, h)).sign(),
            detail::slope(q, exact::Expansion(x, h)).sign());
    }
    check("D", i, 0, 0, detail::discriminant<exact::BoundedDouble>(q).sign(),
          detail::discriminant<exact::Expansion>(q).sign());
  }
  std::printf("plain double decided %d signs, declined %d\n", decided, declined);
  EXPECT_GT(decided, queries);   // most of the five to eleven signs a query
  EXPECT_GT(declined, queries / 10);  // f beside an entry
}

// The Taylor form about a point a few doubles from the entry (sphere_hit.hpp's
// EntryNeighbourhood) against the direct evaluation, at the entry and the midpoints beside it
// and its neighbours: the same side every time.
TEST(SphereFilterShare, TaylorSidesAreTheDirectOnes) {
  constexpr std::uint64_t taylor_seed = 20261222;
  std::printf("seed %llu\n", static_cast<unsigned long long>(taylor_seed));
  std::mt19937_64 random(taylor_seed);
  std::uniform_int_distribution<int> ulps(-3, 3);
  int compared = 0;
  for (int i = 0; i < queries / 4; ++i) {
    const RandomQuery r = random_query(random);
    const detail::Query q{r.ray, r.sphere};
    const SphereEntry e = sphere_entry(r.ray, r.sphere);
    if (!e.hit || e.inside_at_t0 || std::fabs(e.t) < detail::root_floor) continue;
    double x0 = e.t;
    for (int n = ulps(random); n != 0; n += n > 0 ? -1 : 1) x0 = n > 0 ? exact::next_up(x0) : exact::next_down(x0);
    const detail::EntryNeighbourhood around = detail::neighbourhood_of(q, x0);
    for (const double x : {exact::next_down(e.t), e.t, exact::next_up(e.t)})
      for (const double h : {(exact::next_down(x) - x) / 2, 0.0, (exact::next_up(x) - x) / 2}) {
        EXPECT_EQ(detail::side_near(q, around, x, h, nullptr), detail::side_of_entry(q, x, h, nullptr))
            << "query " << i << std::hexfloat << " at " << x << " + " << h << " about " << x0;
        ++compared;
      }
  }
  std::printf("%d sides compared\n", compared);
  EXPECT_GT(compared, queries / 4);  // nine a query that enters its ball after t0: a quarter or more
}

TEST(SphereFilterShare, TangentRaysAndMidpointEntriesReachTheFallback) {
  SphereCounts counts;
  const Ray<double> along_x{{0, 0, 0}, {1, 0, 0}, 0, 10};
  // Tangent: D = 0 exactly, and the entry is the vertex.
  const SphereEntry tangent = sphere_entry(along_x, {{5, 1, 0}, 1}, &counts);
  EXPECT_TRUE(tangent.hit);
  EXPECT_EQ(tangent.t, 5.0);
  const std::uint64_t after_tangent = counts.sign_fallbacks;
  EXPECT_GT(after_tangent, 0u);
  // Entry 4 + 2^-51 exactly on the midpoint of 4 and 4 + 2^-50: f there is exactly 0.
  const std::uint64_t direct_sides = counts.entry_side_fallbacks;
  const SphereEntry midpoint = sphere_entry(along_x, {{6, 0, 0}, 2 - 0x1p-51}, &counts);
  EXPECT_EQ(midpoint.t, 4.0);
  EXPECT_GT(counts.sign_fallbacks, after_tangent);
  EXPECT_GT(counts.entry_side_fallbacks, direct_sides);  // a zero the Taylor form cannot prove
  // 2^-53 inside tangent: D = 2^-52 - 2^-106 rounds to 0 in double, so the estimate is the
  // vertex 5, 2^-26 after the entry, where g = 0 stops the Newton step: the bisection runs.
  const Ray<double> grazing{{0, 1 - 0x1p-53, 0}, {1, 0, 0}, 0, 10};
  const SphereEntry chord = sphere_entry(grazing, {{5, 0, 0}, 1}, &counts);
  ASSERT_TRUE(chord.hit);
  EXPECT_TRUE(oracle::points::is_rounded_entry_time(grazing, {{5, 0, 0}, 1}, chord.t));
  EXPECT_GT(counts.rounding_searches, 0u);
}

}  // namespace
}  // namespace celldda::points
