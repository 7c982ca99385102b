// Hand-worked ray/sphere cases (tangent rays, rays starting inside, touching at t1, balls
// behind or passed, zero and extreme radii, centres on cell boundaries, entries on midpoints
// between doubles, ties between balls), each answer worked out by hand where it is rational
// and left to the CORE reference (oracle/points) where it is not; the reference checks every
// case either way. Every case is rerun under the invariances of sphere_variants.hpp (flips,
// permutations, integer translations, power-of-two scaling, time scaling), which must give
// the identical answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "celldda/points/sphere_hit.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"
#include "sphere_variants.hpp"

namespace celldda::points {
namespace {

constexpr double irrational = std::numeric_limits<double>::quiet_NaN();

Ray<double> ray(double ox, double oy, double oz, double dx, double dy, double dz, double t0,
                double t1) {
  return {{ox, oy, oz}, {dx, dy, dz}, t0, t1};
}

Sphere ball(double x, double y, double z, double r) { return {{x, y, z}, r}; }

struct HitCase {
  const char* why;
  Ray<double> ray;
  Sphere sphere;
  bool hit;
  bool inside;
  double t;  // RN(t_in) by hand, or `irrational` (the reference alone decides)
};

const Ray<double> along_x = ray(0, 0, 0, 1, 0, 0, 0, 10);

const std::vector<HitCase>& hit_cases() {
  static const std::vector<HitCase> cases = {
      {"through the centre: enters at 5 - 1", along_x, ball(5, 0, 0, 1), true, false, 4},
      {"tangent at t = 5 (D = 0)", along_x, ball(5, 1, 0, 1), true, false, 5},
      {"2^-40 beyond tangent", along_x, ball(5, 1 + 0x1p-40, 0, 1), false, false, 0},
      {"2^-40 inside tangent: a short chord", along_x, ball(5, 1 - 0x1p-40, 0, 1), true, false,
       irrational},
      {"starts at the centre", ray(5, 0, 0, 1, 0, 0, 0, 10), ball(5, 0, 0, 1), true, true, 0},
      {"starts on the surface, leaving: the closed ball holds t0",
       ray(6, 0, 0, 1, 0, 0, 0, 10), ball(5, 0, 0, 1), true, true, 0},
      {"starts 2^-40 past the surface", ray(6 + 0x1p-40, 0, 0, 1, 0, 0, 0, 10),
       ball(5, 0, 0, 1), false, false, 0},
      {"inside at t1 only", ray(0, 0, 0, 1, 0, 0, 0, 4.5), ball(5, 0, 0, 1), true, false, 4},
      {"touches at t1", ray(0, 0, 0, 1, 0, 0, 0, 4), ball(5, 0, 0, 1), true, false, 4},
      {"ends one ulp before the surface", ray(0, 0, 0, 1, 0, 0, 0, std::nextafter(4.0, 0.0)),
       ball(5, 0, 0, 1), false, false, 0},
      {"ball behind the ray", along_x, ball(-5, 0, 0, 1), false, false, 0},
      {"ball passed before t0", ray(0, 0, 0, 1, 0, 0, 7, 10), ball(5, 0, 0, 1), false, false, 0},
      {"radius 0 on the ray", along_x, ball(3, 0, 0, 0), true, false, 3},
      {"radius 0, 2^-50 off the ray", along_x, ball(3, 0x1p-50, 0, 0), false, false, 0},
      {"centre on cell boundaries: enters at 2.5 - 0.5", ray(0, 0.5, -0.5, 1, 0, 0, 0, 10),
       ball(2.5, 0.5, -0.5, 0.5), true, false, 2},
      {"half-integer diagonal: 3 - 1.5/sqrt(3)", ray(0.5, 0.5, 0.5, 1, 1, 1, 0, 10),
       ball(3.5, 3.5, 3.5, 1.5), true, false, irrational},
      {"radius 2^58 centred at 2^59", ray(0, 0, 0, 1, 0, 0, 0, 0x1p60),
       ball(0x1p59, 0, 0, 0x1p58), true, false, 0x1p58},
      {"radius 2^60 from its surface at t0 = -2^60", ray(0, 0, 0, 1, 0, 0, -0x1p60, 0x1p60),
       ball(0, 0, 0, 0x1p60), true, true, -0x1p60},
      {"radius 2^-60: 1 - 2^-60 rounds to 1", along_x, ball(1, 0, 0, 0x1p-60), true, false, 1},
      {"radius 2^-60, tangent at 1", along_x, ball(1, 0x1p-60, 0, 0x1p-60), true, false, 1},
      {"entry at -6 (t0 < 0)", ray(0, 0, 0, 1, 0, 0, -10, 10), ball(-5, 0, 0, 1), true, false,
       -6},
      {"entry at -6, the whole range before 0", ray(0, 0, 0, 1, 0, 0, -10, -1), ball(-5, 0, 0, 1),
       true, false, -6},
      {"entry at -2 from t0 < 0, leaving the ball at 0 (f(0) = 0 at the exit root)",
       ray(0, 0, 0, 1, 0, 0, -10, 1), ball(-1, 0, 0, 1), true, false, -2},
      {"entry exactly at 0 from t0 < 0", ray(0, 0, 0, 1, 0, 0, -10, 10), ball(1, 0, 0, 1), true,
       false, 0},
      {"direction 2^-60: enters at 2^59", ray(0, 0, 0, 0x1p-60, 0, 0, 0, 0x1p60),
       ball(0.75, 0, 0, 0.25), true, false, 0x1p59},
      {"entry 4 + 2^-51, the midpoint of 4 and 4 + 2^-50: ties to even 4", along_x,
       ball(6, 0, 0, 2 - 0x1p-51), true, false, 4},
      {"entry 4 + 3 2^-51, the midpoint above odd 4 + 2^-50: ties to 4 + 2^-49", along_x,
       ball(6, 0, 0, 2 - 3 * 0x1p-51), true, false, 4 + 0x1p-49},
      {"entry 4 + 2^-52: rounds down to 4", along_x, ball(6, 0, 0, 2 - 0x1p-52), true, false, 4},
      {"entry 4 + 3 2^-52: rounds up to 4 + 2^-50", along_x, ball(6, 0, 0, 2 - 3 * 0x1p-52), true,
       false, 4 + 0x1p-50},
      {"large coordinates, nearly tangent", ray(0x1p40 + 0.5, 0.5, 0, 1, 0x1p-30, 0, 0, 100),
       ball(0x1p40 + 50.5, 1, 0, 0.5 + 0x1p-20), true, false, irrational},
  };
  return cases;
}

std::string text(const Ray<double>& r, const Sphere& s) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "ray %a %a %a  %a %a %a  [%a, %a]  ball %a %a %a r %a",
                r.origin[0], r.origin[1], r.origin[2], r.direction[0], r.direction[1],
                r.direction[2], r.t0, r.t1, s.center[0], s.center[1], s.center[2], s.radius);
  return buffer;
}

oracle::points::Ball reference_ball(const Sphere& s) { return {s.center, s.radius}; }

TEST(SphereHitCases, HandAnswersAgreeWithTheReference) {
  for (const HitCase& c : hit_cases()) {
    SCOPED_TRACE(c.why);
    const SphereEntry e = sphere_entry(c.ray, c.sphere);
    ASSERT_EQ(e.error, SphereError::none);
    EXPECT_EQ(e.hit, c.hit);
    EXPECT_EQ(oracle::points::ball_meets_segment(c.ray, reference_ball(c.sphere)), c.hit);
    if (!c.hit) continue;
    EXPECT_EQ(e.inside_at_t0, c.inside);
    if (!std::isnan(c.t)) {
      EXPECT_EQ(e.t, c.t) << std::hexfloat << e.t;
    }
    EXPECT_TRUE(oracle::points::is_rounded_entry_time(c.ray, reference_ball(c.sphere), e.t))
        << std::hexfloat << e.t << " reference "
        << oracle::points::approximate_entry_time(c.ray, reference_ball(c.sphere));
  }
}

bool same_entry(const SphereEntry& a, const SphereEntry& b) {
  return a.error == b.error && a.hit == b.hit && a.inside_at_t0 == b.inside_at_t0 &&
         (!a.hit || a.t == b.t);
}

TEST(SphereHitCases, InvariantUnderFlipsPermutationsTranslationsAndScaling) {
  for (const HitCase& c : hit_cases()) {
    SCOPED_TRACE(c.why);
    const SphereEntry expected = sphere_entry(c.ray, c.sphere);
    const std::vector<testing::Query> variants = testing::invariant_variants({c.ray, {c.sphere}});
    EXPECT_GE(variants.size(), 8u);  // at least the flips stay exact and in the domain
    for (const testing::Query& v : variants) {
      const SphereEntry got = sphere_entry(v.ray, v.spheres[0]);
      EXPECT_TRUE(same_entry(got, expected)) << v.how << ": " << text(v.ray, v.spheres[0]);
      for (int k : {-5, 3}) {
        const Ray<double> scaled = testing::time_scaled(v.ray, k);
        if (check_sphere_query(scaled, v.spheres[0]) != SphereError::none) continue;
        SphereEntry expected_scaled = expected;
        expected_scaled.t = std::ldexp(expected.t, -k);
        EXPECT_TRUE(same_entry(sphere_entry(scaled, v.spheres[0]), expected_scaled))
            << v.how << ", time scaled by 2^" << -k << ": " << text(scaled, v.spheres[0]);
      }
    }
  }
}

struct OrderCase {
  const char* why;
  Ray<double> ray;
  Sphere a, b;
  int order;  // sign(t_in(a) - t_in(b)), by hand
};

const std::vector<OrderCase>& order_cases() {
  static const std::vector<OrderCase> cases = {
      {"distinct entries 4 and 7", along_x, ball(5, 0, 0, 1), ball(8, 0, 0, 1), -1},
      {"mirror images across the ray: one irrational entry", along_x, ball(5, 0.5, 0, 1),
       ball(5, -0.5, 0, 1), 0},
      {"one rational entry, two balls: 5 - 1 = 6 - 2", along_x, ball(5, 0, 0, 1),
       ball(6, 0, 0, 2), 0},
      {"both round to 4, exact 4 + 2^-51 after 4", along_x, ball(6, 0, 0, 2 - 0x1p-51),
       ball(5, 0, 0, 1), 1},
      {"both start inside", ray(0, 0, 0, 1, 0, 0, 0, 10), ball(0, 0, 0, 1), ball(0.5, 0, 0, 1),
       0},
      {"inside at t0 = 4 against an entry 4 + 2^-52 that rounds to 4",
       ray(0, 0, 0, 1, 0, 0, 4, 10), ball(4, 0, 0, 1), ball(6, 0, 0, 2 - 0x1p-52), -1},
      {"centre 2^-30 farther from the ray: a shorter chord, entered later", along_x,
       ball(5, 0.5, 0, 1), ball(5, -0.5, 0x1p-30, 1), -1},
      {"same centre, radius 2^-40 smaller: entered later", along_x, ball(5, 0.5, 0, 1),
       ball(5, 0.5, 0, 1 - 0x1p-40), -1},
      {"tangent at 5 against an entry at 5 (B_a < B_b: X + sqrt D_b = 0, D_a = 0)", along_x,
       ball(5, 1, 0, 1), ball(6, 0, 0, 1), 0},
      {"tangent at 5 against an entry at 5 + 2^-52 that rounds to 5 (X + sqrt D_b < 0)",
       along_x, ball(5, 1, 0, 1), ball(6, 0, 0, 1 - 0x1p-52), -1},
      {"entries near 2^20 + 0.25 from a far origin, 2^-40 apart: Y = X^2 + D_b - D_a = 0",
       ray(-0x1p20, 0, 0, 1, 0, 0, 0, 0x1p21), ball(0.75, 0, 0, 0.5),
       ball(0.75 + 0x1p-40, 0x1p-40, 0, 0.5), -1},
      {"entries on either side of 0", ray(0, 0, 0, 1, 0, 0, -10, 10), ball(1.5, 0, 0, 1),
       ball(-1.5, 0, 0, 1), 1},
  };
  return cases;
}

int order_of(const Ray<double>& r, const Sphere& a, const Sphere& b, SphereCounts* counts) {
  const SphereEntry ea = sphere_entry(r, a, counts), eb = sphere_entry(r, b, counts);
  EXPECT_TRUE(ea.hit && eb.hit) << text(r, a) << " / " << text(r, b);
  return compare_entries(r, a, ea, b, eb, counts);
}

TEST(SphereHitCases, EntryOrderAgreesWithTheReferenceAndIsInvariant) {
  SphereCounts counts;
  for (const OrderCase& c : order_cases()) {
    SCOPED_TRACE(c.why);
    EXPECT_EQ(order_of(c.ray, c.a, c.b, &counts), c.order);
    EXPECT_EQ(order_of(c.ray, c.b, c.a, &counts), -c.order);
    EXPECT_EQ(oracle::points::compare_entry_times(c.ray, reference_ball(c.a), reference_ball(c.b)),
              c.order);
    for (const testing::Query& v : testing::invariant_variants({c.ray, {c.a, c.b}}))
      EXPECT_EQ(order_of(v.ray, v.spheres[0], v.spheres[1], &counts), c.order) << v.how;
  }
  // The exact ties (mirror images, 5 - 1 = 6 - 2) and the rounded-equal cases reach the
  // algebraic order, and the exact ties its expansions.
  EXPECT_GT(counts.order_algebraic, 0u);
  EXPECT_GT(counts.sign_fallbacks, 0u);
}

}  // namespace
}  // namespace celldda::points
