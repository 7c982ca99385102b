// Rays, grid conventions and block levels: the vocabulary of contract sections 1 and 2.
#pragma once

#include <array>
#include <cstdint>

namespace celldda {

/// How an integer index owns space along each axis (contract section 1).
enum class Convention : std::uint8_t {
  cell,  ///< index i spans [i - 1/2, i + 1/2): what PointIndexGrid and PointDataGrid bucket into
  node,  ///< index i spans [i, i + 1): what OpenVDB's math::DDA and NanoVDB's HDDA step through
};

/// The largest block level: a block of level L has edge 2^L voxels, and at L = 31 a block
/// origin is still an int32 (0 or -2^31).
inline constexpr unsigned max_level = 31;

/// The lattice a traversal walks: a convention and a block level (0 is the voxel).
struct Grid {
  Convention convention = Convention::cell;
  unsigned level = 0;
};

/// A ray in precision T (float or double). The point at t is the exact rational
/// origin + t * direction, for t in [t0, t1]; nothing is rounded (contract section 2).
template <class T>
struct Ray {
  std::array<T, 3> origin{};
  std::array<T, 3> direction{};
  T t0 = 0;
  T t1 = 0;
};

/// A grid index (voxel or block origin), in the 32-bit range of OpenVDB's Coord.
using Index3 = std::array<std::int32_t, 3>;

/// One run of the traversal: the cell (node, block origin) `ijk` holds the ray's exact point
/// for t from t_enter to t_exit. t_enter == t_exit is a zero-length entry (contract section 3).
template <class T>
struct Entry {
  Index3 ijk{};
  T t_enter = 0;
  T t_exit = 0;
};

}  // namespace celldda
