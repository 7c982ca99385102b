// The only translation unit of the peers that includes OpenVDB.
#include <openvdb/version.h>

#include "celldda_peers/openvdb_dda.hpp"
#include "level_dispatch.hpp"
#include "peer_units.hpp"

namespace celldda::peers {

const char* const openvdb_library = "OpenVDB " CELLDDA_PEER_VERSION(
    OPENVDB_LIBRARY_MAJOR_VERSION_NUMBER, OPENVDB_LIBRARY_MINOR_VERSION_NUMBER, OPENVDB_LIBRARY_PATCH_VERSION_NUMBER);

template <class T>
Driven trace_openvdb(const Ray<T>& ray, Grid grid, std::uint64_t cap, EntryCallback<T> callback, void* context) {
  return at_level(grid.level, [&](auto log2dim) {
    return OpenVdbDda::trace<decltype(log2dim)::value>(ray, grid.convention, cap,
                                                      [&](const Entry<T>& e) { callback(e, context); });
  });
}

template Driven trace_openvdb<float>(const Ray<float>&, Grid, std::uint64_t, EntryCallback<float>, void*);
template Driven trace_openvdb<double>(const Ray<double>&, Grid, std::uint64_t, EntryCallback<double>, void*);

}  // namespace celldda::peers
