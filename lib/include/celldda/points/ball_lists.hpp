// Ball lists: every cell lists each ball that reaches it, so a ray looks into the cells it
// passes and no others, each once, and tests each ball once (contract section 13). The
// alternative to grown_cells.hpp's walk for balls a few cells wide: that walk looks into every
// cell within the largest reach of each cell the ray passes (27 for a reach of one, 9 a step);
// this one looks into one a step, at the price of listing a ball in every cell it reaches.
//
// Setting: as grown_cells.hpp (cells of index-space [n - 1/2, n + 1/2), world boxes through an
// axis-aligned map). The cell box of a closed ball B is the box of cells [lo_a, hi_a] (inclusive)
// whose ends are the exact cells of B's two extreme coordinates on each axis, c_a - r and
// c_a + r (the adapter locates them exactly; a negative scale swaps them).
//
// Claim A (a cell lists what the ray meets in it). Every point x of B lies in a cell of
// box(B): the cell of a coordinate is monotone in it. So if the ray is in B at time t, the cell
// the contract's flat list holds at t (t_enter <= t) lies in box(B), and lists B.
//
// Claim B (each ball once). Let c_0, c_1, ... be the flat list. Each coordinate of c_j is monotone
// in j, so the j with c_j in box(B) form one run, and since every cell of box(B) lists B, the
// walk over the cells that list something (the lists' topology as a tree view) reports the whole
// run, consecutively. At the run's first cell, the cell reported before (if any) lies outside
// box(B); at each later cell of the run, the cell reported before is its predecessor there,
// inside box(B). So a ball is tested at a reported cell c exactly when the cell p reported before
// is not in box(B): once. Consecutive cells of the flat list differ by at most one on each axis
// (the ray is continuous), so a p farther from c on some axis is not c's predecessor in a run,
// hence outside box(B). For a p next to c (c in box(B)), p lies in box(B) exactly when, on each
// axis where p_a != c_a, box(B) extends beyond c_a towards p_a: the listing of B in c keeps
// those six facts as bits (its spill), and the walk's arrival from p asks for some of them.
//
// Claim C (stopping). A ball B not tested before the reported cell c entered at t_c has its
// hit, if any, at t >= t_c exactly: the cell c_m held at its hit time t lists B (Claim A) and is
// reported; were it reported before c, B would have been tested at its run's first cell. So
// t >= t_enter(c_m) >= t_c, and grown_cells.hpp's Claim 3 holds as it is: a hit whose rounded
// time is below RN(t_c) is final. The walk (point_hits.hpp) is grown_cells.hpp's with a reach of
// zero, so it looks into each reported cell once, in order, and stops by Claim 3.
#pragma once

#include <array>
#include <cstdint>

#include "celldda/exact/ieee.hpp"
#include "celldda/ray.hpp"

namespace celldda::points {

/// A ball's cell box: the cells it reaches, `lo[a] <= n_a <= hi[a]` on each axis.
struct CellBox {
  Index3 lo{};
  Index3 hi{};

  /// The number of cells, at most 2^96 (each axis at most 2^32).
  double cells() const {
    double product = 1;
    for (int a = 0; a < 3; ++a) product *= static_cast<double>(std::int64_t{hi[a]} - lo[a] + 1);
    return product;
  }
};

/// What ball lists are built from: a ball's index and its cell box.
struct BallBox {
  std::uint64_t id = 0;
  CellBox box;
};

/// One ball in one cell's list: the ball's index and its spill, the six bits that say on which
/// faces of the cell its box reaches beyond the cell (bit 2a: below on axis a, bit 2a + 1:
/// above).
struct ListedBall {
  std::uint64_t bits = 0;

  /// The largest index a listing holds.
  static constexpr std::uint64_t max_id = (std::uint64_t{1} << 58) - 1;

  /// Ball `id` (at most max_id) listed in `cell`, a cell of `box`.
  static ListedBall of(std::uint64_t id, const CellBox& box, const Index3& cell) {
    std::uint64_t spill = 0;
    for (int a = 0; a < 3; ++a) {
      if (box.lo[a] < cell[a]) spill |= std::uint64_t{1} << (2 * a);
      if (box.hi[a] > cell[a]) spill |= std::uint64_t{1} << (2 * a + 1);
    }
    return {id << 6 | spill};
  }

  /// The spill's six bits.
  static constexpr std::uint64_t spill_bits = 0x3F;

  std::uint64_t id() const { return bits >> 6; }
  /// Whether the ball's box holds the cell the walk came from (Claim B), given arrival_of's
  /// mask for that cell.
  bool listed_at(std::uint64_t arrival) const { return (bits & spill_bits & arrival) == arrival; }
};

/// The spill bits a ball listed in `cell` must have for its box to hold `previous`, the cell
/// reported before it (Claim B); a bit beyond the spill's (bit 6), which no spill has, when
/// there is none, or when it is not next to `cell`, so that every ball of the list is tested.
/// Every cell of a walk asks this, so it is branch-free: which way the walk came is the ray's
/// business, and a branch on it would mispredict.
inline std::uint64_t arrival_of(bool has_previous, const Index3& previous, const Index3& cell) {
  constexpr std::uint64_t never = ListedBall::spill_bits + 1;
  std::uint64_t arrival = 0;
  bool far = !has_previous;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t step = std::int64_t{previous[a]} - cell[a];
    arrival |= static_cast<std::uint64_t>(step == -1) << (2 * a);
    arrival |= static_cast<std::uint64_t>(step == 1) << (2 * a + 1);
    far = far | (static_cast<std::uint64_t>(step + 1) > 2);  // step outside [-1, 1]
  }
  return exact::select(far, never, arrival);
}

}  // namespace celldda::points
