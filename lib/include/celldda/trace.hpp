// One entry point for every mode: validate, set up, iterate under a cap.
#pragma once

#include <cstdint>
#include <cstring>

#include "celldda/exact/path_counts.hpp"
#include "celldda/exact_dda.hpp"
#include "celldda/fast_dda.hpp"
#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda/seed_dda.hpp"
#include "celldda/validate.hpp"

namespace celldda {

/// The traversal algorithm.
enum class Mode : std::uint8_t {
  exact,  ///< the contract's list with correctly rounded times (exact_dda.hpp)
  seed,   ///< OpenVDB's math::DDA on the +1/2 offset origin: the baseline (seed_dda.hpp)
  fast,   ///< exact ends, times from the inverse direction, no fallback (fast_dda.hpp)
};

/// The name of a mode, as the command line spells it.
constexpr const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::exact: return "exact";
    case Mode::seed: return "seed";
    case Mode::fast: return "fast";
  }
  return "unknown";
}

/// Reads a mode name; false when `name` is none.
inline bool parse_mode(const char* name, Mode& mode) {
  for (Mode m : {Mode::exact, Mode::seed, Mode::fast}) {
    if (std::strcmp(name, mode_name(m)) == 0) {
      mode = m;
      return true;
    }
  }
  return false;
}

/// What a call of trace() did.
struct TraceResult {
  RayError error = RayError::none;  ///< why nothing was traced, or none
  std::uint64_t entries = 0;        ///< entries passed to the sink
  bool truncated = false;           ///< the list had more than max_entries entries
  exact::PathCounts path_counts;    ///< exact decisions and their fallbacks (exact mode, set-up)
};

/// Traces `ray` at `grid` in `mode`, calling `sink(const Entry<T>&)` for each entry in order,
/// at most `max_entries` times. Every input terminates: an invalid ray is rejected with its
/// reason before any entry, and the cap bounds the seed mode, which may not stop by itself.
/// A grid.level above max_level is rejected too. No heap allocation, no exception.
template <class T, class Sink>
TraceResult trace(const Ray<T>& ray, Grid grid, Mode mode, std::uint64_t max_entries, Sink&& sink) {
  TraceResult result;
  if (grid.level > max_level) {
    result.error = RayError::level_out_of_range;
    return result;
  }
  VoxelSpan span;
  result.error = validate(ray, grid.convention, span, result.path_counts);
  if (result.error != RayError::none) return result;
  // The count is a local, not result.entries: the sink may write memory, and result's would
  // then be stored and reloaded every step.
  const auto drive = [&](auto& dda) {
    Entry<T> entry;
    std::uint64_t entries = 0;
    while (dda.next(entry)) {
      if (entries == max_entries) {
        result.truncated = true;
        break;
      }
      sink(static_cast<const Entry<T>&>(entry));
      ++entries;
    }
    result.entries = entries;
  };
  switch (mode) {
    // Exact mode's policy is made in place (its set-up waits less, run_length_dda.hpp), fast
    // mode's copied in: made in place, g++ 12 reloads it every step (scripts/bench, long rays:
    // 2.4 ns a step to 4.6). Each is the form measured the faster for its mode.
    case Mode::exact: {
      ExactDDA<T> dda(ray, grid, span);
      drive(dda);
      result.path_counts += dda.crossings().path_counts();
      break;
    }
    case Mode::seed: {
      SeedDDA<T> dda(ray, grid);
      drive(dda);
      break;
    }
    case Mode::fast: {
      FastDDA<T> dda(ray, grid, span, FastCrossings<T>(ray));
      drive(dda);
      break;
    }
  }
  return result;
}

}  // namespace celldda
