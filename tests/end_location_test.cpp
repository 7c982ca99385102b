// locate_ends_quickly, the set-up's filter for all six end voxels at once: wherever it answers
// it must give locate()'s voxels, and it must decline every point within the filter's slack of
// a face or outside int32. Both of its forms (the portable loop and, where built, the AVX2
// one) run on hand-picked points and on seeded random rays, some aimed at faces, and the
// random run shows the filter serves almost every ray and declined some.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "celldda/exact/location.hpp"

namespace celldda::exact {
namespace {

using Voxels = std::array<std::int64_t, 3>;
using Quick = bool (*)(const std::array<double, 3>&, const std::array<double, 3>&, double, double,
                       double, Voxels&, Voxels&);

struct Form {
  const char* name;
  Quick quick;
};

std::array<Form, 2> forms() {
#if defined(__AVX2__) && defined(__FMA__)
  return {{{"portable", detail::locate_ends_quickly_portable}, {"avx2", detail::locate_ends_quickly_avx2}}};
#else
  std::printf("this build has no AVX2 and FMA: the portable form runs twice\n");
  return {{{"portable", detail::locate_ends_quickly_portable}, {"portable", detail::locate_ends_quickly_portable}}};
#endif
}

// The ray's six points by locate(); false when any is outside int32 (the filter must decline).
bool located_one_by_one(const std::array<double, 3>& o, const std::array<double, 3>& d, double t0,
                        double t1, double h, Voxels& first, Voxels& last) {
  PathCounts counts;
  bool in_int32 = true;
  for (int a = 0; a < 3; ++a) {
    const Located f = locate(o[a], d[a], t0, h, counts), l = locate(o[a], d[a], t1, h, counts);
    const auto fits = [](const Located& x) { return x.in_range && x.index >= INT32_MIN && x.index <= INT32_MAX; };
    in_int32 = in_int32 && fits(f) && fits(l);
    first[a] = f.index;
    last[a] = l.index;
  }
  return in_int32;
}

std::string describe(const std::array<double, 3>& o, const std::array<double, 3>& d, double t0,
                     double t1, double h) {
  char text[400];
  std::snprintf(text, sizeof text, "o (%a, %a, %a) d (%a, %a, %a) t0 %a t1 %a h %a", o[0], o[1], o[2],
                d[0], d[1], d[2], t0, t1, h);
  return text;
}

// Checks one ray in both forms; returns whether the filter answered.
bool check(const std::array<double, 3>& o, const std::array<double, 3>& d, double t0, double t1, double h) {
  Voxels first{}, last{};
  const bool in_int32 = located_one_by_one(o, d, t0, t1, h, first, last);
  bool answered[2]{};
  for (int f = 0; f < 2; ++f) {
    const Form form = forms()[f];
    Voxels quick_first{-7, -7, -7}, quick_last{-7, -7, -7};
    answered[f] = form.quick(o, d, t0, t1, h, quick_first, quick_last);
    if (!answered[f]) {
      EXPECT_EQ(quick_first, (Voxels{-7, -7, -7})) << form.name << " wrote when declining: " << describe(o, d, t0, t1, h);
      continue;
    }
    EXPECT_TRUE(in_int32) << form.name << " answered outside int32: " << describe(o, d, t0, t1, h);
    EXPECT_EQ(quick_first, first) << form.name << ": " << describe(o, d, t0, t1, h);
    EXPECT_EQ(quick_last, last) << form.name << ": " << describe(o, d, t0, t1, h);
  }
  EXPECT_EQ(answered[0], answered[1]) << "the forms disagree on answering: " << describe(o, d, t0, t1, h);
  return answered[0];
}

TEST(EndLocation, AnswersAwayFromFacesAndDeclinesOnThem) {
  for (const double h : {0.5, 0.0}) {
    EXPECT_TRUE(check({0.25, -3.125, 7.75}, {1, -0.5, 0.0625}, 0, 2, h));
    // A start exactly on a face, and an end one ulp beside one: within the slack.
    EXPECT_FALSE(check({1 - h, 0.25, 0.25}, {1, 1, 1}, 0, 0.5, h));
    EXPECT_FALSE(check({0.25, 0.25, 0.25}, {1, 1, 1}, 0, std::nextafter(3 - h - 0.25, 0.0), h));
    // Voxels beyond int32, at either end, and points beyond 2^40 or overflowing to inf.
    EXPECT_FALSE(check({0x1p31 + 0.25, 0, 0}, {1, 1, 1}, 0, 1, h));
    EXPECT_FALSE(check({0.25, 0.25, 0.25}, {0, 0, -1}, 0, 0x1p31 + 8, h));
    EXPECT_FALSE(check({0.25, 0.25, 0.25}, {0x1p1000, 1, 1}, 0, 0x1p1000, h));
    EXPECT_FALSE(check({0x1p41 + 0.5, 0.25, 0.25}, {1, 1, 1}, 0, 1, h));
  }
}

TEST(EndLocation, RandomRaysAgreeWithLocate) {
  const unsigned seed = 20261217;
  std::printf("seed %u\n", seed);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-20, 34), small(-16, 16), kind(0, 9);
  const int trials = 40000;
  int answered = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const double h = trial % 2 ? 0.5 : 0.0;
    std::array<double, 3> o{}, d{};
    for (int a = 0; a < 3; ++a) {
      o[a] = std::ldexp(unit(random), exponent(random));
      d[a] = unit(random);
      // Three rays in ten start on a face or a few ulps beside one.
      if (kind(random) < 1) o[a] = std::nextafter(small(random) - h, small(random) > 0 ? 1e9 : -1e9);
      if (kind(random) < 1) o[a] = small(random) - h;
    }
    const double t0 = kind(random) < 5 ? 0 : unit(random) * 8;
    const double t1 = t0 + std::ldexp(std::fabs(unit(random)), exponent(random) / 2);
    answered += check(o, d, t0, t1, h);
    if (HasFailure()) return;
  }
  std::printf("the filter answered %d of %d rays\n", answered, trials);
  EXPECT_GT(answered, trials * 6 / 10);  // most rays are nowhere near a face
  EXPECT_LT(answered, trials);           // and the faces and int32's ends were declined
}

}  // namespace
}  // namespace celldda::exact
