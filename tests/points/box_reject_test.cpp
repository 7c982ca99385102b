// box_reject.hpp: the quick bounding-box refusal never refuses a ball the segment meets (every
// refusal checked against the CORE reference, on near misses built to graze the box and the
// ball, and on segments that end just past the ball's extreme point, where only the widening
// keeps the box), does refuse the clear misses a walk tests most, and leaves boxes the segment
// meets to the exact path; the ends it settles for that path (sphere_hit.hpp) never change an
// answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "celldda/exact/expansion.hpp"
#include "celldda/points/box_reject.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"

namespace celldda::points {
namespace {

TEST(BoxReject, LeavesEveryBoxTheSegmentMeetsToTheExactPath) {
  const std::array<double, 3> c{1, 1, 1};
  // Tangent to the ball where it touches its box's face x = 2: meets the box, hits the ball.
  EXPECT_FALSE(box_surely_missed(Ray<double>{{2, 1, -5}, {0, 0, 1}, 0, 10}, c, 1));
  // Through the box's corner region, missing the ball: the box is met, so no refusal.
  EXPECT_FALSE(box_surely_missed(Ray<double>{{1.9, 1.9, -5}, {0, 0, 1}, 0, 10}, c, 1));
  // Ending exactly on the box's face.
  EXPECT_FALSE(box_surely_missed(Ray<double>{{-3, 1, 1}, {1, 0, 0}, 0, 3}, c, 1));
}

TEST(BoxReject, RefusesClearMisses) {
  const std::array<double, 3> c{1, 1, 1};
  EXPECT_TRUE(box_surely_missed(Ray<double>{{2.5, 1, -5}, {0, 0, 1}, 0, 10}, c, 1));  // d_x = 0, beside
  EXPECT_TRUE(box_surely_missed(Ray<double>{{-9, 9, 1}, {1, 0, 0}, 0, 20}, c, 1));     // above the slab
  EXPECT_TRUE(box_surely_missed(Ray<double>{{-9, 1, 1}, {1, 0, 0}, 0, 7}, c, 1));      // ends before it
  EXPECT_TRUE(box_surely_missed(Ray<double>{{5, 1, 1}, {1, 0, 0}, 0, 7}, c, 1));       // starts after it
  // Just beyond the face x = 2 by a few ulps at a small scale: still refused.
  EXPECT_TRUE(box_surely_missed(Ray<double>{{std::nextafter(2.0, 3.0) + 0x1p-40, 1, -5}, {0, 0, 1}, 0, 10}, c, 1));
}

// Rays that graze a ball's box or surface: aimed at a point of the box's surface moved by a
// tiny amount in or out, at coordinates from 2^-30 to 2^40.
TEST(BoxReject, NeverRefusesABallTheSegmentMeets) {
  const std::uint64_t seed = 20261217;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 40), nudge_exponent(-50, -10);
  std::uint64_t refused = 0, refused_checked = 0, met = 0;
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::ldexp(1.0, exponent(random));
    Sphere ball{{unit(random) * scale, unit(random) * scale, unit(random) * scale}, (1 + unit(random)) * scale / 4};
    std::array<double, 3> target{};
    const int face = static_cast<int>(random() % 3);
    for (int a = 0; a < 3; ++a) target[a] = ball.center[a] + unit(random) * ball.radius;
    const double nudge = std::ldexp(unit(random), nudge_exponent(random)) * scale;
    target[face] = ball.center[face] + (random() % 2 ? 1 : -1) * ball.radius + nudge;
    Ray<double> ray;
    for (int a = 0; a < 3; ++a) {
      ray.origin[a] = target[a] + unit(random) * 4 * scale;
      ray.direction[a] = target[a] - ray.origin[a];
    }
    if (random() % 4 == 0) {  // an axis-parallel ray: d = 0 on two axes
      const int along = static_cast<int>(random() % 3);
      for (int a = 0; a < 3; ++a)
        if (a != along) {
          ray.origin[a] = target[a];
          ray.direction[a] = 0;
        }
      if (ray.direction[along] == 0) ray.direction[along] = scale;
    }
    ray.t0 = 0;
    ray.t1 = random() % 3 ? 2 : 1;
    if (check_sphere_query(ray, ball) != SphereError::none) continue;
    const bool meets = oracle::points::ball_meets_segment(ray, oracle::points::Ball{ball.center, ball.radius});
    met += meets;
    if (box_surely_missed(ray, ball.center, ball.radius)) {
      ++refused;
      ASSERT_FALSE(meets) << "query " << i << " refused a ball the segment meets";
      ++refused_checked;
    }
  }
  std::printf("%llu refused, %llu of the balls met\n", static_cast<unsigned long long>(refused),
              static_cast<unsigned long long>(met));
  EXPECT_GT(refused, 1000u);  // the grazing misses include refusable ones
  EXPECT_GT(met, 1000u);      // and enough hits to be refused wrongly
  EXPECT_EQ(refused_checked, refused);
}

// Segments that end just past a ball's extreme point c_x - r, on the ray y = c_y, z = c_z:
// t1 is the first double at which o_x + t d_x >= c_x - r exactly, so the segment meets the
// ball at its very end, and the box's entry time is within rounding of t1. Random scales and
// directions whose reciprocals are inexact make fl(c_x - r), fl(1 / d_x) and the product round
// either way: without its widening the box test refuses some of these.
TEST(BoxReject, KeepsSegmentsEndingJustPastTheBallsExtremePoint) {
  const std::uint64_t seed = 20261224;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(1, 2);
  std::uniform_int_distribution<int> exponent(-20, 20);
  // Whether o + t d has reached the extreme point c - r moving the way d does, exactly.
  const auto reaches = [](double o, double t, double d, double c, double r) {
    const int side = (exact::Expansion(o) + exact::Expansion(t) * exact::Expansion(d) -
                      exact::Expansion(c) + exact::Expansion(r)).sign();
    return (d > 0 ? side : -side) >= 0;
  };
  int kept = 0;
  for (int i = 0; i < 4000; ++i) {
    const double scale = std::ldexp(1.0, exponent(random));
    const Sphere ball{{unit(random) * scale, unit(random) * scale, unit(random) * scale}, unit(random) * scale / 3};
    const double d = (random() % 2 ? 1 : -1) * unit(random) * std::ldexp(1.0, exponent(random));
    const double o = ball.center[0] + (d > 0 ? -1 : 1) * (4 + unit(random)) * scale;
    const double extreme = d > 0 ? ball.center[0] - ball.radius : ball.center[0] + ball.radius;
    const double r_signed = d > 0 ? ball.radius : -ball.radius;  // the extreme point c - r_signed
    double t1 = (extreme - o) / d;
    while (!reaches(o, t1, d, ball.center[0], r_signed)) t1 = std::nextafter(t1, 1e300);
    while (reaches(o, std::nextafter(t1, -1e300), d, ball.center[0], r_signed)) t1 = std::nextafter(t1, -1e300);
    const Ray<double> ray{{o, ball.center[1], ball.center[2]}, {d, 0, 0}, 0, t1};
    ASSERT_EQ(check_sphere_query(ray, ball), SphereError::none) << "query " << i;
    ASSERT_TRUE(oracle::points::ball_meets_segment(ray, oracle::points::Ball{ball.center, ball.radius}))
        << "query " << i;
    ASSERT_FALSE(box_surely_missed(ray, ball.center, ball.radius))
        << "query " << i << std::hexfloat << ": ball " << ball.center[0] << " " << ball.center[1] << " "
        << ball.center[2] << " r " << ball.radius << ", ray o_x " << o << " d_x " << d << " t1 " << t1;
    ASSERT_TRUE(sphere_entry(ray, ball).hit) << "query " << i;
    ++kept;
  }
  EXPECT_EQ(kept, 4000);
}

TEST(BoxReject, SphereEntryCountsItsRefusals) {
  SphereCounts counts;
  const SphereEntry far = sphere_entry(Ray<double>{{-9, 9, 1}, {1, 0, 0}, 0, 20}, Sphere{{1, 1, 1}, 1}, &counts);
  EXPECT_FALSE(far.hit);
  EXPECT_EQ(counts.box_rejections, 1u);
  EXPECT_EQ(counts.sign_tests, 0u);  // the exact path never ran
  // The segment [0, 10] starts and ends outside the box (z in [0, 2] for t in [5, 7]): only
  // D's sign is asked.
  const SphereEntry corner = sphere_entry(Ray<double>{{1.9, 1.9, -5}, {0, 0, 1}, 0, 10}, Sphere{{1, 1, 1}, 1}, &counts);
  EXPECT_FALSE(corner.hit);
  EXPECT_EQ(counts.box_rejections, 1u);
  EXPECT_EQ(counts.sign_tests, 1u);
  EXPECT_EQ(counts.box_settled_ends, 2u);
  // Starting in the box at t = 6 (z = 1): the signs at t0 are asked, not those at t1.
  const SphereEntry inside = sphere_entry(Ray<double>{{1.5, 1, -5}, {0, 0, 1}, 6, 10}, Sphere{{1, 1, 1}, 1}, &counts);
  EXPECT_TRUE(inside.hit && inside.inside_at_t0);
  EXPECT_EQ(counts.sign_tests, 2u);
  EXPECT_EQ(counts.box_settled_ends, 3u);
}

// The signs an end outside the box settles: segments whose ends lie a few ulps from the box's
// faces and from the ball's surface, either side, where a wrong settlement would show. Every
// answer is checked against the CORE reference (hit, start inside, the rounded entry), and
// both kinds of end, settled and asked, are met many times.
TEST(BoxReject, SettledEndsNeverChangeAnAnswer) {
  const std::uint64_t seed = 20261222;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 40), ulps(-4, 4);
  SphereCounts counts;
  std::uint64_t hits = 0, queries = 0;
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::ldexp(1.0, exponent(random));
    const Sphere ball{{unit(random) * scale, unit(random) * scale, unit(random) * scale},
                      (1 + unit(random)) * scale / 4};
    Ray<double> ray{};
    std::array<double, 3> target{};
    for (int a = 0; a < 3; ++a) {
      target[a] = ball.center[a] + unit(random) * 1.2 * ball.radius;
      ray.origin[a] = target[a] + unit(random) * 4 * scale;
      ray.direction[a] = target[a] - ray.origin[a];
    }
    // Times where the line crosses the box's faces and the ball's surface (to double precision),
    // moved by a few ulps: each end is one of them, or 0 or 2, beyond the box.
    std::vector<double> near{0, 2};
    for (int a = 0; a < 3; ++a)
      for (double side : {-1.0, 1.0})
        near.push_back((ball.center[a] + side * ball.radius - ray.origin[a]) / ray.direction[a]);
    ray.t0 = 0;
    ray.t1 = 2;
    if (check_sphere_query(ray, ball) != SphereError::none) continue;
    const oracle::points::Ball reference{ball.center, ball.radius};
    if (oracle::points::ball_meets_segment(ray, reference)) {
      // The entry, and the exit 2 v - entry about the vertex v = d . (c - o) / d . d.
      const double entry = oracle::points::approximate_entry_time(ray, reference);
      double dc = 0, dd = 0;
      for (int a = 0; a < 3; ++a) {
        dc += ray.direction[a] * (ball.center[a] - ray.origin[a]);
        dd += ray.direction[a] * ray.direction[a];
      }
      near.push_back(entry);
      near.push_back(2 * dc / dd - entry);
    }
    const auto nudged = [&](double t) {
      for (int n = ulps(random); n != 0; n += n > 0 ? -1 : 1)
        t = n > 0 ? std::nextafter(t, 3.0) : std::nextafter(t, -3.0);
      return t;
    };
    double t0 = nudged(near[random() % near.size()]), t1 = nudged(near[random() % near.size()]);
    if (t0 > t1) std::swap(t0, t1);
    ray.t0 = t0;
    ray.t1 = t1;
    if (check_sphere_query(ray, ball) != SphereError::none) continue;
    ++queries;
    const SphereEntry e = sphere_entry(ray, ball, &counts);
    const bool meets = oracle::points::ball_meets_segment(ray, reference);
    ASSERT_EQ(e.hit, meets) << "query " << i;
    if (!meets) continue;
    ++hits;
    const Ray<double> start{ray.origin, ray.direction, ray.t0, ray.t0};
    ASSERT_EQ(e.inside_at_t0, oracle::points::ball_meets_segment(start, reference)) << "query " << i;
    ASSERT_TRUE(oracle::points::is_rounded_entry_time(ray, reference, e.t)) << "query " << i;
  }
  std::printf("%llu queries, %llu hits, %llu ends settled, %llu signs asked\n",
              static_cast<unsigned long long>(queries), static_cast<unsigned long long>(hits),
              static_cast<unsigned long long>(counts.box_settled_ends),
              static_cast<unsigned long long>(counts.sign_tests));
  EXPECT_GT(hits, 2000u);
  EXPECT_GT(counts.box_settled_ends, 5000u);
  EXPECT_GT(counts.sign_tests, counts.box_settled_ends / 4);  // ends near the box are asked too
}

}  // namespace
}  // namespace celldda::points
