// The only translation unit of the peers that includes NanoVDB.
#include <nanovdb/NanoVDB.h>

#include "celldda_peers/nanovdb_dda.hpp"
#include "level_dispatch.hpp"
#include "peer_units.hpp"

namespace celldda::peers {

const char* const nanovdb_library = "NanoVDB " CELLDDA_PEER_VERSION(
    NANOVDB_MAJOR_VERSION_NUMBER, NANOVDB_MINOR_VERSION_NUMBER, NANOVDB_PATCH_VERSION_NUMBER);

template <class T>
Driven trace_nanovdb(Peer peer, const Ray<T>& ray, Grid grid, std::uint64_t cap, EntryCallback<T> callback,
                     void* context) {
  const auto sink = [&](const Entry<T>& e) { callback(e, context); };
  if (peer == Peer::nanovdb_hdda) return NanoVdbHdda::trace(ray, grid.convention, grid.level, cap, sink);
  return at_level(grid.level, [&](auto log2dim) {
    return NanoVdbDda::trace<decltype(log2dim)::value>(ray, grid.convention, cap, sink);
  });
}

template Driven trace_nanovdb<float>(Peer, const Ray<float>&, Grid, std::uint64_t, EntryCallback<float>, void*);
template Driven trace_nanovdb<double>(Peer, const Ray<double>&, Grid, std::uint64_t, EntryCallback<double>, void*);

}  // namespace celldda::peers
