// locate_voxel's filter of all three axes at once (celldda/tree/instant.hpp): wherever it
// answers it must give the axis-by-axis location's voxel and on-face bits, and it must decline
// every axis within the filter's slack of a face (unless the coordinate is exact) or beyond
// 2^40. Both of its forms (the portable loop and, where built, the AVX2 one) run on hand-picked
// instants and on seeded random ones, many of them on or beside faces, and the random run shows
// the filter serves almost every instant of a random ray and declined some.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "celldda/tree/instant.hpp"

namespace celldda::tree {
namespace {

using Quick = bool (*)(const Line&, const Instant&, double, InstantVoxel&);

struct Form {
  const char* name;
  Quick quick;
};

std::array<Form, 2> forms() {
#if defined(__AVX2__) && defined(__FMA__)
  return {{{"portable", detail::locate_voxel_quickly_portable}, {"avx2", detail::locate_voxel_quickly_avx2}}};
#else
  std::printf("this build has no AVX2 and FMA: the portable form runs twice\n");
  return {{{"portable", detail::locate_voxel_quickly_portable}, {"portable", detail::locate_voxel_quickly_portable}}};
#endif
}

std::string describe(const Line& line, const Instant& instant) {
  char text[400];
  std::snprintf(text, sizeof text, "o (%a, %a, %a) d (%a, %a, %a) h %a instant (axis %d, %a)",
                line.origin[0], line.origin[1], line.origin[2], line.direction[0], line.direction[1],
                line.direction[2], line.h, instant.axis, instant.value);
  return text;
}

// Checks one instant in both forms against the axis-by-axis location; returns whether the
// filter answered.
bool check(const Line& line, const Instant& instant) {
  const double time = detail::estimated_time(line, instant);
  exact::PathCounts counts;
  const InstantVoxel expected = detail::locate_voxel_one_by_one(line, instant, time, counts);
  bool answered[2]{};
  for (int f = 0; f < 2; ++f) {
    const Form form = forms()[f];
    InstantVoxel quick;
    quick.at = {-7, -7, -7};
    quick.on_face = 0x80;
    answered[f] = form.quick(line, instant, time, quick);
    if (!answered[f]) {
      EXPECT_EQ(quick.at, (std::array<std::int64_t, 3>{-7, -7, -7}))
          << form.name << " wrote when declining: " << describe(line, instant);
      EXPECT_EQ(quick.on_face, 0x80u) << form.name << " wrote when declining: " << describe(line, instant);
      continue;
    }
    EXPECT_EQ(quick.at, expected.at) << form.name << ": " << describe(line, instant);
    EXPECT_EQ(quick.on_face, expected.on_face) << form.name << ": " << describe(line, instant);
  }
  EXPECT_EQ(answered[0], answered[1]) << "the forms disagree on answering: " << describe(line, instant);
  return answered[0];
}

TEST(InstantVoxelFilter, AnswersAwayFromFacesAndOnExactOnesAndDeclinesNearThem) {
  for (const double h : {0.5, 0.0}) {
    const Line moving{{0.1, 0.3, -0.7}, {0.37, -1.3, 0.011}, h};
    // A parameter value, and a crossing (its own axis exactly on the face: on_face).
    EXPECT_TRUE(check(moving, Instant{-1, 0.25}));
    EXPECT_TRUE(check(moving, Instant{1, 2 - h}));
    // An axis that does not move, its origin exactly on a face (on_face) or beside one.
    EXPECT_TRUE(check(Line{{1 - h, 0.3, 0.3}, {0, 1, 1}, h}, Instant{-1, 0.1}));
    EXPECT_TRUE(check(Line{{std::nextafter(1 - h, 2.0), 0.3, 0.3}, {0, 1, 1}, h}, Instant{-1, 0.1}));
    // Another axis reaching its face at the crossing's instant (a diagonal tie), or one ulp
    // of time beside it: within the slack.
    EXPECT_FALSE(check(Line{{0.25, 0.25, 0.1}, {1, 1, 0.5}, h}, Instant{0, 2 - h}));
    EXPECT_FALSE(check(Line{{0.25, std::nextafter(0.25, 1.0), 0.1}, {1, 1, 0.5}, h}, Instant{0, 2 - h}));
    // A point beyond 2^40, and one whose guess overflows.
    EXPECT_FALSE(check(Line{{0x1p41, 0.3, 0.3}, {1, 1, 1}, h}, Instant{-1, 0.5}));
    EXPECT_FALSE(check(Line{{0.3, 0.3, 0.3}, {0x1p1000, 1, 1}, h}, Instant{-1, 0x1p1000}));
  }
  // In cells x = 1/2 - 2^-54 rounds up into cell 1 (fl(x + 1/2) = 1) yet lies in cell 0: an
  // exact coordinate outside the guessed voxel is declined, not trusted.
  EXPECT_FALSE(check(Line{{0.5 - 0x1p-54, 0, 0}, {0, 1, 1}, 0.5}, Instant{-1, 0.5}));
}

TEST(InstantVoxelFilter, RandomInstantsAgreeWithTheAxisByAxisLocation) {
  const unsigned seed = 20261225;
  std::printf("seed %u\n", seed);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-20, 30), small(-16, 16), kind(0, 9), axis(-1, 2);
  const int trials = 40000;
  int answered = 0, random_rays = 0, random_answered = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Line line;
    line.h = trial % 2 ? 0.5 : 0.0;
    // Half the rays random, half on the lattice: origins on faces, ulps beside them or on
    // quarters, small integer directions (diagonal ties at crossings), some axes still.
    const bool lattice = trial % 4 >= 2;
    for (int a = 0; a < 3; ++a) {
      if (!lattice) {
        line.origin[a] = std::ldexp(unit(random), exponent(random));
        line.direction[a] = unit(random);
        continue;
      }
      const double face = small(random) - line.h;
      const int which = kind(random);
      line.origin[a] = which < 4 ? face : which < 7 ? std::nextafter(face, which < 6 ? 1e9 : -1e9)
                                                    : face + 0.25 * small(random);
      line.direction[a] = kind(random) < 2 ? 0 : small(random);
    }
    if (line.direction[0] == 0 && line.direction[1] == 0 && line.direction[2] == 0) line.direction[0] = 1;
    Instant instant;
    instant.axis = axis(random);
    if (instant.axis >= 0 && line.direction[instant.axis] == 0) instant.axis = -1;  // crossings move
    instant.value = instant.axis < 0 ? (lattice ? 0.5 * small(random) : unit(random) * 8)
                                     : small(random) - line.h;
    const bool filtered = check(line, instant);
    answered += filtered;
    if (!lattice) {
      ++random_rays;
      random_answered += filtered;
    }
    if (HasFailure()) return;
  }
  std::printf("the filter answered %d of %d instants, %d of the %d on random rays\n", answered,
              trials, random_answered, random_rays);
  EXPECT_GT(random_answered, random_rays * 9 / 10);  // a random ray's instants are off faces
  EXPECT_LT(answered, trials);                       // and some near faces were declined
}

}  // namespace
}  // namespace celldda::tree
