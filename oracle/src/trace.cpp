// The exact traversal straight from its definition: c(t) is constant between consecutive
// boundary crossings, so sampling it at every crossing instant and once inside every open
// interval between them, then run-length encoding the samples, is the whole answer.
// Zero-length entries fall out of the samples at the instants; no tie rule is coded.
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include <gmpxx.h>

#include "axis_crossings.hpp"
#include "celldda_oracle/exact_range.hpp"
#include "celldda_oracle/oracle.hpp"
#include "exact_ray.hpp"
#include "membership.hpp"
#include "run_length_list.hpp"
#include "validation.hpp"

namespace celldda::oracle {
namespace {

/// Sets `instant` to the next time in (t0, t1) at which some axis meets a boundary and pops it
/// from every axis that meets one then; false when none is left. Crossings at t0 or t1
/// themselves are skipped: the ends are sampled on their own.
bool next_instant(std::array<AxisCrossings, 3>& crossings, const ExactRay& ray,
                  mpq_class& instant) {
  for (;;) {
    const mpq_class* earliest = nullptr;
    for (const AxisCrossings& axis : crossings) {
      if (!axis.empty() && (earliest == nullptr || axis.front() < *earliest)) {
        earliest = &axis.front();
      }
    }
    if (earliest == nullptr || *earliest >= ray.t1) return false;
    instant = *earliest;
    for (AxisCrossings& axis : crossings) {
      if (!axis.empty() && axis.front() == instant) axis.pop();
    }
    if (instant > ray.t0) return true;
  }
}

/// Samples c over the pieces of [t0, t1] into `runs`, until the end or the cap.
class PieceSampler {
 public:
  PieceSampler(const ExactRay& ray, Grid grid, RunLengthList& runs) : c_(ray, grid), runs_(runs) {}

  const Membership& membership() const { return c_; }

  /// The instant t, as a piece of its own.
  bool add_instant(const mpq_class& t) { return runs_.add(c_.at(t), t, t); }

  /// The open interval (low, high), sampled at its midpoint.
  bool add_open_interval(const mpq_class& low, const mpq_class& high) {
    mpz_mul(mid_num_.get_mpz_t(), low.get_num_mpz_t(), high.get_den_mpz_t());
    mpz_addmul(mid_num_.get_mpz_t(), high.get_num_mpz_t(), low.get_den_mpz_t());
    mpz_mul(mid_den_.get_mpz_t(), low.get_den_mpz_t(), high.get_den_mpz_t());
    mpz_mul_2exp(mid_den_.get_mpz_t(), mid_den_.get_mpz_t(), 1);
    return runs_.add(c_.at(mid_num_, mid_den_), low, high);
  }

 private:
  Membership c_;
  RunLengthList& runs_;
  mpz_class mid_num_;  // scratch for the midpoint, unreduced
  mpz_class mid_den_;
};

void sample_pieces(const ExactRay& ray, Grid grid, RunLengthList& runs) {
  PieceSampler sampler(ray, grid, runs);
  if (!sampler.add_instant(ray.t0) || ray.t0 == ray.t1) return;

  const Membership& c = sampler.membership();
  std::array<AxisCrossings, 3> crossings{
      AxisCrossings(c.axis(0), c.index_at(0, ray.t0), c.index_at(0, ray.t1)),
      AxisCrossings(c.axis(1), c.index_at(1, ray.t0), c.index_at(1, ray.t1)),
      AxisCrossings(c.axis(2), c.index_at(2, ray.t0), c.index_at(2, ray.t1))};
  // About one entry per crossing: fewer where same-sign crossings tie, more where mixed-sign
  // ones do or an end is on a boundary.
  runs.reserve(1 + crossings[0].size() + crossings[1].size() + crossings[2].size());
  mpq_class previous = ray.t0;
  mpq_class instant;
  while (next_instant(crossings, ray, instant)) {
    if (!sampler.add_open_interval(previous, instant) || !sampler.add_instant(instant)) return;
    std::swap(previous, instant);
  }
  if (sampler.add_open_interval(previous, ray.t1)) sampler.add_instant(ray.t1);
}

}  // namespace

Answer trace(const std::array<double, 8>& ray, Grid grid, std::size_t max_entries) {
  if (grid.level > max_level) {
    throw std::invalid_argument("celldda::oracle::trace: level above celldda::max_level");
  }
  Answer answer;
  answer.error = validate(ray, grid.convention);
  if (answer.error != RayError::none) return answer;

  RunLengthList runs(max_entries);
  sample_pieces(to_exact(ray), grid, runs);
  answer.entries = std::move(runs.entries());
  answer.truncated = runs.truncated();
  return answer;
}

Answer trace_world(const std::array<double, 8>& ray, const WorldMap& map, Grid grid,
                   std::size_t max_entries) {
  if (grid.level > max_level) {
    throw std::invalid_argument("celldda::oracle::trace_world: level above celldda::max_level");
  }
  for (int a = 0; a < 3; ++a) {
    if (!(map.scale[a] != 0) || !std::isfinite(map.scale[a]) || !std::isfinite(map.translation[a]))
      throw std::invalid_argument("celldda::oracle::trace_world: a zero or non-finite map");
  }
  Answer answer;
  for (double value : ray) {
    if (!std::isfinite(value)) {
      answer.error = RayError::non_finite;
      return answer;
    }
  }
  const ExactRay index_ray = to_index_space(to_exact(ray), map.translation, map.scale);
  answer.error = validate(ray, index_ray, grid.convention);
  if (answer.error != RayError::none) return answer;

  RunLengthList runs(max_entries);
  sample_pieces(index_ray, grid, runs);
  answer.entries = std::move(runs.entries());
  answer.truncated = runs.truncated();
  return answer;
}

namespace {

ExactRay exact_line(const Line& line, const mpq_class& t_low, const mpq_class& t_high) {
  ExactRay exact = to_exact({line[0], line[1], line[2], line[3], line[4], line[5], 0, 0});
  exact.t0 = t_low;
  exact.t1 = t_high;
  return exact;
}

ExactRay exact_line(const Line& line, const WorldMap& map, const mpq_class& t_low,
                    const mpq_class& t_high) {
  return to_index_space(exact_line(line, t_low, t_high), map.translation, map.scale);
}

}  // namespace

std::vector<ExactEntry> trace_exact_range(const Line& line, Grid grid, const mpq_class& t_low,
                                          const mpq_class& t_high, std::size_t max_entries,
                                          bool& truncated) {
  RunLengthList runs(max_entries);
  sample_pieces(exact_line(line, t_low, t_high), grid, runs);
  truncated = runs.truncated();
  return std::move(runs.entries());
}

Index3 cell_at(const Line& line, Grid grid, const mpq_class& t) {
  return Membership(exact_line(line, t, t), grid).at(t);
}

std::vector<ExactEntry> trace_exact_range(const Line& line, const WorldMap& map, Grid grid,
                                          const mpq_class& t_low, const mpq_class& t_high,
                                          std::size_t max_entries, bool& truncated) {
  RunLengthList runs(max_entries);
  sample_pieces(exact_line(line, map, t_low, t_high), grid, runs);
  truncated = runs.truncated();
  return std::move(runs.entries());
}

Index3 cell_at(const Line& line, const WorldMap& map, Grid grid, const mpq_class& t) {
  return Membership(exact_line(line, map, t, t), grid).at(t);
}

}  // namespace celldda::oracle
