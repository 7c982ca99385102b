// The reasons a ray is rejected (contract section 2), shared by the library, the oracle and
// the text format so that every implementation names a rejection the same way.
#pragma once

#include <cstdint>

namespace celldda {

/// Why a ray cannot be traced. `none` means it can.
enum class RayError : std::uint8_t {
  none,
  non_finite,          ///< an origin, direction or t component is NaN or infinite
  zero_direction,      ///< the direction is (±0, ±0, ±0)
  reversed_range,      ///< t0 > t1
  index_out_of_range,  ///< the traversal would reach an index outside int32 (OpenVDB's Coord)
  level_out_of_range,  ///< not the ray's fault: the requested block level exceeds max_level
};

/// The reason as printed after `error n` in the trace format.
constexpr const char* describe(RayError error) {
  switch (error) {
    case RayError::none: return "none";
    case RayError::non_finite: return "non-finite input";
    case RayError::zero_direction: return "zero direction";
    case RayError::reversed_range: return "t0 greater than t1";
    case RayError::index_out_of_range: return "index outside the 32-bit range";
    case RayError::level_out_of_range: return "block level above 31";
  }
  return "unknown";
}

}  // namespace celldda
