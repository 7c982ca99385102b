// Test support: the point queries (celldda/points/point_hits.hpp) of one scene and ray against
// the brute force: every ball tested by oracle/points's CORE reference (hit or not, the exact
// order of entry times, ties by index), never by the library. Shared by the OpenVDB tests,
// the properties and the fuzz target.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "celldda/points/look_ahead.hpp"
#include "celldda/points/point_hits.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/ray.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"

namespace celldda::testing {

/// The reference's ball of a sphere whose centre is a double (no tail).
inline oracle::points::Ball reference_ball(const points::Sphere& s) { return {s.center, s.radius}; }

inline std::vector<oracle::points::Ball> reference_balls(const std::vector<points::Sphere>& spheres) {
  std::vector<oracle::points::Ball> balls;
  for (const points::Sphere& s : spheres) balls.push_back(reference_ball(s));
  return balls;
}

/// Every ball the ray meets, in exact entry order, ties by index: the brute force.
inline std::vector<std::uint64_t> brute_force_hits(const std::vector<oracle::points::Ball>& balls,
                                                   const Ray<double>& ray) {
  std::vector<std::uint64_t> hits;
  for (std::uint64_t n = 0; n < balls.size(); ++n)
    if (oracle::points::ball_meets_segment(ray, balls[n])) hits.push_back(n);
  std::stable_sort(hits.begin(), hits.end(), [&](std::uint64_t a, std::uint64_t b) {
    return oracle::points::compare_entry_times(ray, balls[a], balls[b]) < 0;
  });
  return hits;
}

/// A scene's buckets, recording every point tested. The cursor passes the look-ahead's hooks
/// on (celldda/points/look_ahead.hpp) and, with `force_look_ahead`, asks for the look-ahead
/// even where the buckets' own cursor would not (ball lists too small to gain from it): the
/// walk with it and the walk without must give the same answers.
template <class Buckets>
struct RecordingBuckets {
  const Buckets& buckets;
  std::vector<std::uint64_t>& tested;
  bool force_look_ahead = false;

  template <class Inner>
  struct Cursor {
    using InnerCursor = std::remove_reference_t<Inner>;  // const where cursor() returns a const reference
    Inner inner;  // the buckets' own cursor (an object, or a const reference)
    std::vector<std::uint64_t>& tested;
    bool force_look_ahead;
    template <class F>
    bool for_each_point(const Index3& cell, F&& f) {
      return inner.for_each_point(cell, [&](std::uint64_t id, const points::Sphere& ball) {
        tested.push_back(id);
        return f(id, ball);
      });
    }
    bool looks_ahead() const { return force_look_ahead || points::look_ahead_wanted(inner); }
    void prefetch_cell(const Index3& cell) {
      if constexpr (points::detail::has_prefetch_cell<InnerCursor>::value) inner.prefetch_cell(cell);
    }
    void prefetch_contents(const Index3& cell) {
      if constexpr (points::detail::has_prefetch_contents<InnerCursor>::value) inner.prefetch_contents(cell);
    }
  };
  auto cursor() const {
    return Cursor<decltype(buckets.cursor())>{buckets.cursor(), tested, force_look_ahead};
  }
};

/// What one ray's check found.
struct PointHitsCheck {
  std::string difference;  ///< empty when every query agrees with the brute force
  std::vector<std::uint64_t> expected;  ///< the brute force's hits, in order
  std::uint64_t tested_for_all = 0;     ///< balls for_each_hit tested
  std::uint64_t tested_for_first = 0;   ///< balls first_hit tested
};

namespace detail {

inline std::string id_list(const std::vector<std::uint64_t>& ids) {
  std::string text;
  for (std::uint64_t id : ids) text += " " + std::to_string(id);
  return text.empty() ? " (none)" : text;
}

}  // namespace detail

namespace detail {

// for_each_hit and first_hit on `scene`, the points they test recorded, against the brute
// force's `check.expected`: a difference, or empty. `all` gets for_each_hit's ids, in order.
template <class ReachView, class Buckets>
std::string check_ordered_queries(const points::PointScene<ReachView, Buckets>& scene, bool force_look_ahead,
                                  const std::vector<oracle::points::Ball>& balls, const Ray<double>& ray,
                                  PointHitsCheck& check, std::vector<std::uint64_t>& all) {
  std::vector<std::uint64_t> tested;
  const RecordingBuckets<Buckets> recording{scene.buckets, tested, force_look_ahead};
  const points::PointScene<ReachView, RecordingBuckets<Buckets>> recorded{
      scene.reach_view, recording, scene.map, scene.reach, scene.walk};
  all.clear();
  std::vector<double> times;
  const points::PointQueryStatus status = points::for_each_hit(recorded, ray, [&](const points::PointHit& h) {
    all.push_back(h.id);
    times.push_back(h.t);
    return true;
  });
  check.tested_for_all = tested.size();
  if (!status.ok()) return "a ray in the domain was refused";
  if (all != check.expected)
    return "all hits:" + detail::id_list(all) + "\nexpected:" + detail::id_list(check.expected);
  for (std::size_t i = 0; i < all.size(); ++i)
    if (!oracle::points::is_rounded_entry_time(ray, balls[all[i]], times[i])) {
      char times_text[96];
      std::snprintf(times_text, sizeof times_text, " (t %a, the reference's entry near %a)", times[i],
                    oracle::points::approximate_entry_time(ray, balls[all[i]]));
      return "point " + std::to_string(all[i]) + ": its time is not the rounded entry time" + times_text;
    }
  std::sort(tested.begin(), tested.end());
  if (std::adjacent_find(tested.begin(), tested.end()) != tested.end()) return "a point tested twice";
  tested.clear();
  const std::optional<points::PointHit> first = points::first_hit(recorded, ray);
  check.tested_for_first = tested.size();
  if (first.has_value() != !check.expected.empty() ||
      (first && (first->id != check.expected.front() || first->t != times.front())))
    return "first hit:" + detail::id_list(first ? std::vector<std::uint64_t>{first->id} : std::vector<std::uint64_t>{});
  return "";
}

}  // namespace detail

/// Checks for_each_hit (the ids in order, each time the entry time correctly rounded, no ball
/// tested twice), first_hit and any_hit on `scene` for a ray in the sphere domain; `balls[n]`
/// is point n's ball as the reference sees it. The first two run as the scene's cursor
/// chooses and, where that cursor can look ahead (it has the hooks of look_ahead.hpp), with
/// the look-ahead forced on as well.
template <class ReachView, class Buckets>
PointHitsCheck check_point_hits(const points::PointScene<ReachView, Buckets>& scene,
                                const std::vector<oracle::points::Ball>& balls, const Ray<double>& ray) {
  PointHitsCheck check;
  check.expected = brute_force_hits(balls, ray);
  std::vector<std::uint64_t> all;
  check.difference = detail::check_ordered_queries(scene, false, balls, ray, check, all);
  if (!check.difference.empty()) return check;
  using SceneCursor = std::remove_reference_t<decltype(scene.buckets.cursor())>;
  if constexpr (points::detail::has_prefetch_hooks<SceneCursor>) {
    PointHitsCheck ahead = check;
    std::vector<std::uint64_t> all_ahead;
    const std::string difference = detail::check_ordered_queries(scene, true, balls, ray, ahead, all_ahead);
    if (!difference.empty()) {
      check.difference = "with the look-ahead forced, " + difference;
      return check;
    }
  }
  const std::optional<points::PointHit> any = points::any_hit(scene, ray);
  if (any.has_value() != !check.expected.empty() ||
      (any && std::find(all.begin(), all.end(), any->id) == all.end()))
    check.difference = "any hit:" + detail::id_list(any ? std::vector<std::uint64_t>{any->id}
                                                        : std::vector<std::uint64_t>{});
  return check;
}

/// The same, for balls whose centres are doubles.
template <class ReachView, class Buckets>
PointHitsCheck check_point_hits(const points::PointScene<ReachView, Buckets>& scene,
                                const std::vector<points::Sphere>& balls, const Ray<double>& ray) {
  return check_point_hits(scene, reference_balls(balls), ray);
}

}  // namespace celldda::testing
