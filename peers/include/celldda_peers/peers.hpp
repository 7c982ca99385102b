// The traversals of OpenVDB and NanoVDB as the gate and `celldda trace --mode` run them:
// the real openvdb::math::DDA, nanovdb::DDA and nanovdb::HDDA (node convention: the ray as it
// is; cell convention: the seed's recipe, origin + 1/2 in the ray's precision), through the
// one adapter of node_dda_driver.hpp. This header includes neither library: each peer is
// compiled in its own translation unit (src/openvdb_peer.cpp, src/nanovdb_peer.cpp).
#pragma once

#include <cstdint>
#include <type_traits>

#include "celldda/ray.hpp"
#include "celldda/trace.hpp"

namespace celldda::peers {

/// An outside library's traversal.
enum class Peer : std::uint8_t { openvdb_dda, nanovdb_dda, nanovdb_hdda };
inline constexpr Peer all_peers[] = {Peer::openvdb_dda, Peer::nanovdb_dda, Peer::nanovdb_hdda};

/// Levels a peer traces at: OpenVDB's and NanoVDB's DDAs take the block size as a template
/// argument, instantiated for 0..12 (leaf 3, lower internal node 7, upper internal node 12).
inline constexpr unsigned max_peer_level = 12;

/// The mode name: openvdb-dda, nanovdb-dda, nanovdb-hdda.
const char* peer_name(Peer peer);
/// The library and the version this build was compiled against, e.g. "OpenVDB 10.0.1".
const char* peer_library(Peer peer);
/// Reads a mode name; false when `name` is no peer.
bool parse_peer(const char* name, Peer& peer);

/// Called once per entry, in order.
template <class T>
using EntryCallback = void (*)(const Entry<T>& entry, void* context);

/// Traces `ray` at `grid` with `peer`, at most `max_entries` entries. The ray is first checked
/// as celldda checks it (contract section 2: the peers themselves validate nothing, and loop or
/// overflow on invalid input), so a rejection carries the contract's reason; a level above
/// max_peer_level is rejected as level_out_of_range. path_counts stays zero.
template <class T>
TraceResult trace_peer(Peer peer, const Ray<T>& ray, Grid grid, std::uint64_t max_entries,
                       EntryCallback<T> callback, void* context);

/// trace_peer with any callable `sink(const Entry<T>&)`.
template <class T, class Sink>
TraceResult trace_peer_with(Peer peer, const Ray<T>& ray, Grid grid, std::uint64_t max_entries, Sink&& sink) {
  using SinkType = std::remove_reference_t<Sink>;
  return trace_peer<T>(
      peer, ray, grid, max_entries,
      [](const Entry<T>& entry, void* context) { (*static_cast<SinkType*>(context))(entry); },
      const_cast<void*>(static_cast<const void*>(&sink)));
}

}  // namespace celldda::peers
