// The query's domain (sphere_hit.hpp): each rejection names its reason and decides nothing;
// the domain's ends themselves are accepted and decided.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "celldda/points/sphere_hit.hpp"

namespace celldda::points {
namespace {

const Ray<double> plain{{0, 0, 0}, {1, 0, 0}, 0, 10};
const Sphere unit{{5, 0, 0}, 1};

SphereError error_of(const Ray<double>& ray, const Sphere& sphere) {
  const SphereEntry e = sphere_entry(ray, sphere);
  EXPECT_FALSE(e.hit && e.error != SphereError::none);
  return e.error;
}

TEST(SphereDomain, EachBadInputIsRejectedWithItsReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Ray<double> r = plain;
  r.origin[1] = nan;
  EXPECT_EQ(error_of(r, unit), SphereError::non_finite);
  r = plain;
  r.t0 = nan;
  EXPECT_EQ(error_of(r, unit), SphereError::non_finite);
  r = plain;
  r.t1 = inf;
  EXPECT_EQ(error_of(r, unit), SphereError::non_finite);
  EXPECT_EQ(error_of(plain, {{5, inf, 0}, 1}), SphereError::non_finite);
  EXPECT_EQ(error_of(plain, {{5, 0, 0}, nan}), SphereError::non_finite);
  r = plain;
  r.direction = {0, -0.0, 0};
  EXPECT_EQ(error_of(r, unit), SphereError::zero_direction);
  r = plain;
  r.t0 = 11;
  EXPECT_EQ(error_of(r, unit), SphereError::reversed_range);
  EXPECT_EQ(error_of(plain, {{5, 0, 0}, -0x1p-10}), SphereError::negative_radius);
  EXPECT_EQ(error_of(plain, {{5, 0, 0}, 0x1p61}), SphereError::outside_domain);
  EXPECT_EQ(error_of(plain, {{5, std::nextafter(0x1p-60, 0.0), 0}, 1}),
            SphereError::outside_domain);
  r = plain;
  r.direction[2] = -std::nextafter(0x1p60, inf);
  EXPECT_EQ(error_of(r, unit), SphereError::outside_domain);
  r = plain;
  r.t1 = 0x1p61;
  EXPECT_EQ(error_of(r, unit), SphereError::outside_domain);
  r = plain;
  r.origin[0] = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(error_of(r, unit), SphereError::outside_domain);
}

// A walk checks its ray once and each ball with detail::check_ball: for a ray the domain
// accepts, that must give check_sphere_query's answer, reason for reason.
TEST(SphereDomain, TheBallCheckOfAWalkGivesTheFullCheckOnAnAcceptedRay) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Sphere with_bad_tail = unit;
  with_bad_tail.center_tail[1][0] = 0x1p-113;  // below the 2^-112 grid
  Sphere with_large_tail = unit;
  with_large_tail.center_tail[0][0] = 0x1p-40;  // above 2^-52 |centre|
  Sphere with_good_tail = unit;
  with_good_tail.center_tail[0][0] = 0x1p-60;
  const Sphere balls[] = {unit,
                          {{5, inf, 0}, 1},
                          {{nan, 0, 0}, -1},
                          {{5, 0, 0}, nan},
                          {{5, 0, 0}, -0x1p-10},
                          {{0x1p61, 0, 0}, -1},
                          {{5, 0, 0}, 0x1p61},
                          {{5, std::nextafter(0x1p-60, 0.0), 0}, 1},
                          {{0, 0, 0}, 0},
                          with_bad_tail,
                          with_large_tail,
                          with_good_tail};
  const Ray<double> accepted[] = {plain,
                                  {{-0x1p60, 3, 0x1p-60}, {1, -0x1p-60, 0}, -0x1p60, 0x1p60}};
  for (const Ray<double>& ray : accepted) {
    ASSERT_EQ(check_sphere_query(ray, Sphere{}), SphereError::none);
    for (const Sphere& ball : balls) {
      EXPECT_EQ(detail::check_ball(ball, has_center_tail(ball)), check_sphere_query(ray, ball))
          << "centre " << ball.center[0] << " " << ball.center[1] << " " << ball.center[2]
          << " radius " << ball.radius;
      const SphereEntry full = sphere_entry(ray, ball);
      const SphereEntry walked = detail::sphere_entry_of_valid_ray(ray, ball, nullptr);
      EXPECT_EQ(full.error, walked.error);
      EXPECT_EQ(full.hit, walked.hit);
      EXPECT_EQ(full.t, walked.t);
    }
  }
}

TEST(SphereDomain, EachReasonHasItsOwnWords) {
  std::set<std::string> names;
  for (SphereError e : {SphereError::none, SphereError::non_finite, SphereError::zero_direction,
                        SphereError::reversed_range, SphereError::negative_radius,
                        SphereError::outside_domain})
    names.insert(describe(e));
  EXPECT_EQ(names.size(), 6u);
  EXPECT_EQ(names.count("unknown"), 0u);
  EXPECT_STREQ(describe(SphereError::none), "none");
  EXPECT_STREQ(describe(SphereError::outside_domain), "input magnitude outside [2^-60, 2^60]");
  EXPECT_STREQ(describe(static_cast<SphereError>(200)), "unknown");
}

TEST(SphereDomain, TheEndsOfTheDomainAreDecided) {
  // Radius -0 is a point; 2^-60 and 2^60 are inside the domain.
  EXPECT_TRUE(sphere_entry(plain, {{5, 0, 0}, -0.0}).hit);
  EXPECT_FALSE(sphere_entry(plain, {{5, 0x1p-60, 0}, -0.0}).hit);
  const SphereEntry tiny = sphere_entry(plain, {{5, 0x1p-60, 0x1p-60}, 0x1p-60});
  EXPECT_EQ(tiny.error, SphereError::none);
  EXPECT_FALSE(tiny.hit);  // the axis is sqrt(2) 2^-60 from the centre
  // The largest magnitudes: enters where (x - 2^60)^2 + 2^-120 = 2^120, x ~ 2^-181, at
  // t = 1 + 2^-241, which rounds to 1.
  const Ray<double> long_ray{{-0x1p60, 0x1p60, 0}, {0x1p60, 0, 0}, 0, 0x1p60};
  const SphereEntry huge = sphere_entry(long_ray, {{0x1p60, 0x1p60, 0x1p-60}, 0x1p60});
  EXPECT_EQ(huge.error, SphereError::none);
  EXPECT_TRUE(huge.hit);
  EXPECT_FALSE(huge.inside_at_t0);
  EXPECT_EQ(huge.t, 1.0);
}

}  // namespace
}  // namespace celldda::points
