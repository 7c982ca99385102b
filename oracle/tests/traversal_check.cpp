#include "traversal_check.hpp"

#include <cstdint>
#include <limits>
#include <set>
#include <sstream>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <gmpxx.h>

namespace celldda::oracle_test {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Point = Kernel::Point_3;
using Segment = Kernel::Segment_3;
using Box = Kernel::Iso_cuboid_3;

std::string describe_box(const Index3& ijk) {
  std::ostringstream text;
  text << '(' << ijk[0] << ' ' << ijk[1] << ' ' << ijk[2] << ')';
  return text.str();
}

/// The ray and the lattice in exact rationals, computed from the contract's definitions.
class Geometry {
 public:
  Geometry(const std::array<double, 8>& ray, Grid grid)
      : t0_(ray[6]),
        t1_(ray[7]),
        offset_(grid.convention == Convention::cell ? mpq_class(-1, 2) : mpq_class(0)),
        edge_(static_cast<long>(std::int64_t{1} << grid.level)) {
    for (int a = 0; a < 3; ++a) {
      origin_[a] = ray[a];
      direction_[a] = ray[3 + a];
    }
  }

  const mpq_class& t0() const { return t0_; }
  const mpq_class& t1() const { return t1_; }
  std::int64_t edge() const { return edge_.get_si(); }
  int direction_sign(int a) const { return sgn(direction_[a]); }

  mpq_class coordinate(int a, const mpq_class& t) const { return origin_[a] + t * direction_[a]; }

  Point point(const mpq_class& t) const {
    return Point(FT(coordinate(0, t)), FT(coordinate(1, t)), FT(coordinate(2, t)));
  }

  /// The closed box of the block with origin ijk: [b + s, b + s + D] per axis.
  Box closed_box(const Index3& ijk) const {
    return Box(Point(FT(low(ijk, 0)), FT(low(ijk, 1)), FT(low(ijk, 2))),
               Point(FT(high(ijk, 0)), FT(high(ijk, 1)), FT(high(ijk, 2))));
  }

  /// Whether the half-open block with origin ijk, [b + s, b + s + D), holds the point at t.
  bool holds(const Index3& ijk, const mpq_class& t) const {
    for (int a = 0; a < 3; ++a) {
      const mpq_class x = coordinate(a, t);
      if (x < low(ijk, a) || x >= high(ijk, a)) return false;
    }
    return true;
  }

  /// Whether the point at t is on a block boundary s + k*D along axis a.
  bool on_boundary(int a, const mpq_class& t) const {
    const mpq_class blocks = (coordinate(a, t) - offset_) / edge_;
    return blocks.get_den() == 1;
  }

 private:
  mpq_class low(const Index3& ijk, int a) const { return mpq_class(ijk[a]) + offset_; }
  mpq_class high(const Index3& ijk, int a) const { return low(ijk, a) + edge_; }

  std::array<mpq_class, 3> origin_;
  std::array<mpq_class, 3> direction_;
  mpq_class t0_;
  mpq_class t1_;
  mpq_class offset_;
  mpz_class edge_;
};

class Checker {
 public:
  Checker(const std::array<double, 8>& ray, Grid grid, const oracle::Answer& answer)
      : geometry_(ray, grid), entries_(answer.entries), truncated_(answer.truncated) {}

  std::vector<std::string> run() {
    if (entries_.empty()) {
      if (!truncated_) problem("no entries for a traced ray");
      return problems_;
    }
    check_list();
    for (std::size_t i = 0; i < entries_.size(); ++i) check_entry(i);
    check_nothing_missing();
    return problems_;
  }

 private:
  void problem(std::size_t i, const std::string& what) {
    problems_.push_back("entry " + std::to_string(i) + ": " + what);
  }
  void problem(const std::string& what) { problems_.push_back(what); }

  void check_list() {
    if (entries_.front().t_enter != geometry_.t0()) problem(0, "does not enter at t0");
    if (!truncated_ && entries_.back().t_exit != geometry_.t1()) {
      problem(entries_.size() - 1, "does not exit at t1");
    }
    std::set<Index3> seen;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const oracle::ExactEntry& entry = entries_[i];
      if (entry.t_enter > entry.t_exit) problem(i, "exits before it enters");
      if (!seen.insert(entry.ijk).second) problem(i, describe_box(entry.ijk) + " appears twice");
      for (int a = 0; a < 3; ++a) {
        if (entry.ijk[a] % geometry_.edge() != 0) problem(i, "origin not a multiple of 2^L");
      }
      if (i == 0) continue;
      const oracle::ExactEntry& before = entries_[i - 1];
      if (before.t_exit != entry.t_enter) problem(i, "does not enter where the last exited");
      for (int a = 0; a < 3; ++a) {
        const std::int64_t step = std::int64_t{entry.ijk[a]} - before.ijk[a];
        const std::int64_t expected = geometry_.direction_sign(a) * geometry_.edge();
        if (step != 0 && step != expected) problem(i, "axis " + std::to_string(a) + " jumps");
      }
    }
  }

  void check_entry(std::size_t i) {
    const oracle::ExactEntry& entry = entries_[i];
    const Box box = geometry_.closed_box(entry.ijk);
    // The piece is a segment (or a point); it lies in the convex closed box exactly when
    // both of its ends do, which implies CGAL::do_intersect(piece, box).
    for (const mpq_class* t : {&entry.t_enter, &entry.t_exit}) {
      if (box.has_on_unbounded_side(geometry_.point(*t))) {
        problem(i, "the segment leaves the closed box " + describe_box(entry.ijk));
      }
    }
    if (entry.t_enter == entry.t_exit) {
      if (!geometry_.holds(entry.ijk, entry.t_enter)) {
        problem(i, "the half-open box does not hold the point of a zero-length entry");
      }
      check_zero_length(i);
    } else {
      const mpq_class middle = (entry.t_enter + entry.t_exit) / 2;
      if (!geometry_.holds(entry.ijk, middle)) {
        problem(i, "the half-open box does not hold the middle of the entry");
      }
      if (i > 0 && entries_[i - 1].t_enter != entries_[i - 1].t_exit) check_same_sign_step(i);
    }
  }

  /// A zero-length entry at t: t0 == t1, or a + axis and a - axis on a boundary at t, or
  /// a + axis at t1, or a - axis at t0.
  void check_zero_length(std::size_t i) {
    const mpq_class& t = entries_[i].t_enter;
    if (geometry_.t0() == geometry_.t1()) return;
    bool plus_on_boundary = false;
    bool minus_on_boundary = false;
    for (int a = 0; a < 3; ++a) {
      if (!geometry_.on_boundary(a, t)) continue;
      if (geometry_.direction_sign(a) > 0) plus_on_boundary = true;
      if (geometry_.direction_sign(a) < 0) minus_on_boundary = true;
    }
    const bool explained = (plus_on_boundary && minus_on_boundary) ||
                           (t == geometry_.t1() && plus_on_boundary) ||
                           (t == geometry_.t0() && minus_on_boundary);
    if (!explained) problem(i, "zero-length entry without a mixed-sign tie or an end");
  }

  /// Between two entries of positive length the step is a jump on same-sign axes only:
  /// a + axis and a - axis stepping together must leave a zero-length entry between.
  void check_same_sign_step(std::size_t i) {
    bool up = false;
    bool down = false;
    for (int a = 0; a < 3; ++a) {
      if (entries_[i].ijk[a] > entries_[i - 1].ijk[a]) up = true;
      if (entries_[i].ijk[a] < entries_[i - 1].ijk[a]) down = true;
    }
    if (up && down) problem(i, "axes step in both directions at once");
  }

  /// The segment is connected, so a box it enters but that is missing from the list would
  /// touch some listed box: searching the 26 neighbours of each listed box is enough.
  void check_nothing_missing() {
    const mpq_class& end = truncated_ ? entries_.back().t_exit : geometry_.t1();
    if (end == geometry_.t0()) return;
    const Segment segment(geometry_.point(geometry_.t0()), geometry_.point(end));
    std::set<Index3> listed;
    for (const oracle::ExactEntry& entry : entries_) listed.insert(entry.ijk);
    std::set<Index3> neighbours;
    const std::int64_t edge = geometry_.edge();
    for (const Index3& ijk : listed) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const std::array<std::int64_t, 3> n{ijk[0] + dx * edge, ijk[1] + dy * edge,
                                                ijk[2] + dz * edge};
            if (!fits_int32(n)) continue;
            const Index3 neighbour{static_cast<std::int32_t>(n[0]), static_cast<std::int32_t>(n[1]),
                                   static_cast<std::int32_t>(n[2])};
            if (listed.count(neighbour) == 0) neighbours.insert(neighbour);
          }
        }
      }
    }
    for (const Index3& ijk : neighbours) {
      const Box box = geometry_.closed_box(ijk);
      if (!CGAL::do_intersect(segment, box)) continue;
      const auto meet = CGAL::intersection(segment, box);
      const Segment* inside = meet ? boost::get<Segment>(&*meet) : nullptr;
      // A segment that enters the open box meets the closed one in a segment whose middle
      // is in the interior.
      if (inside != nullptr && box.bounded_side(CGAL::midpoint(
                                   inside->source(), inside->target())) == CGAL::ON_BOUNDED_SIDE) {
        problem("the segment enters " + describe_box(ijk) + ", which is not listed");
      }
    }
  }

  static bool fits_int32(const std::array<std::int64_t, 3>& n) {
    for (std::int64_t v : n) {
      if (v < std::numeric_limits<std::int32_t>::min() ||
          v > std::numeric_limits<std::int32_t>::max()) {
        return false;
      }
    }
    return true;
  }

  Geometry geometry_;
  const std::vector<oracle::ExactEntry>& entries_;
  bool truncated_;
  std::vector<std::string> problems_;
};

}  // namespace

std::vector<std::string> check_traversal(const std::array<double, 8>& ray, Grid grid,
                                         const oracle::Answer& answer) {
  return Checker(ray, grid, answer).run();
}

}  // namespace celldda::oracle_test
