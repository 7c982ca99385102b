// How a user turns the stepping of OpenVDB's or NanoVDB's node DDA into the contract's entry
// list (voxel, t_enter, t_exit): the loop `do { ... } while (dda.step())` their ray marchers
// use, with the first voxel entered at t0, each step's time() as the exit of one voxel and the
// entry of the next, and the last voxel left at t1. The one adapter the benchmarks, the
// `celldda trace` peer modes and the gate share.
#pragma once

#include <cstdint>

#include "celldda/ray.hpp"

namespace celldda::peers {

/// What driving one ray did.
struct Driven {
  std::uint64_t entries = 0;  ///< entries passed to the sink
  bool truncated = false;     ///< cut at the cap
};

/// Drives an initialised `dda` (voxel(), step(), time()) over [t0, t1], at most `cap`
/// entries; the recipes need not stop by themselves (t + tDelta == t), the cap bounds them.
template <class T, class Dda, class Sink>
inline Driven drive_node_dda(Dda& dda, T t0, T t1, std::uint64_t cap, Sink&& sink) {
  Driven driven;
  T enter = t0;
  for (;;) {
    const auto& voxel = dda.voxel();
    Entry<T> entry{{voxel[0], voxel[1], voxel[2]}, enter, t1};
    const bool more = dda.step();
    if (more) entry.t_exit = static_cast<T>(dda.time());
    sink(static_cast<const Entry<T>&>(entry));
    ++driven.entries;
    if (!more) return driven;
    if (driven.entries == cap) {
      driven.truncated = true;
      return driven;
    }
    enter = entry.t_exit;
  }
}

}  // namespace celldda::peers
