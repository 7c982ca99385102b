#include "celldda_peers/peers.hpp"

#include <cstring>

#include "celldda/validate.hpp"
#include "peer_units.hpp"

namespace celldda::peers {

const char* peer_name(Peer peer) {
  switch (peer) {
    case Peer::openvdb_dda: return "openvdb-dda";
    case Peer::nanovdb_dda: return "nanovdb-dda";
    case Peer::nanovdb_hdda: return "nanovdb-hdda";
  }
  return "unknown";
}

const char* peer_library(Peer peer) { return peer == Peer::openvdb_dda ? openvdb_library : nanovdb_library; }

bool parse_peer(const char* name, Peer& peer) {
  for (Peer p : all_peers)
    if (std::strcmp(name, peer_name(p)) == 0) {
      peer = p;
      return true;
    }
  return false;
}

template <class T>
TraceResult trace_peer(Peer peer, const Ray<T>& ray, Grid grid, std::uint64_t max_entries,
                       EntryCallback<T> callback, void* context) {
  TraceResult result;
  if (grid.level > max_peer_level) {
    result.error = RayError::level_out_of_range;
    return result;
  }
  VoxelSpan span;
  exact::PathCounts ignored;
  result.error = validate(ray, grid.convention, span, ignored);
  if (result.error != RayError::none) return result;
  const Driven driven = peer == Peer::openvdb_dda ? trace_openvdb(ray, grid, max_entries, callback, context)
                                                  : trace_nanovdb(peer, ray, grid, max_entries, callback, context);
  result.entries = driven.entries;
  result.truncated = driven.truncated;
  return result;
}

template TraceResult trace_peer<float>(Peer, const Ray<float>&, Grid, std::uint64_t, EntryCallback<float>, void*);
template TraceResult trace_peer<double>(Peer, const Ray<double>&, Grid, std::uint64_t, EntryCallback<double>, void*);

}  // namespace celldda::peers
