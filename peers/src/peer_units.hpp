// What each peer's translation unit provides to peers.cpp: a validated ray traced at a
// supported level.
#pragma once

#include "celldda_peers/node_dda_driver.hpp"
#include "celldda_peers/peers.hpp"

/// "X.Y.Z" from a library's three version macros.
#define CELLDDA_PEER_STRING(x) #x
#define CELLDDA_PEER_VERSION(major, minor, patch) \
  CELLDDA_PEER_STRING(major) "." CELLDDA_PEER_STRING(minor) "." CELLDDA_PEER_STRING(patch)

namespace celldda::peers {

/// OpenVDB's math::DDA (openvdb_peer.cpp).
template <class T>
Driven trace_openvdb(const Ray<T>& ray, Grid grid, std::uint64_t cap, EntryCallback<T> callback, void* context);
/// OpenVDB's version, "OpenVDB X.Y.Z".
extern const char* const openvdb_library;

/// NanoVDB's DDA or HDDA (nanovdb_peer.cpp).
template <class T>
Driven trace_nanovdb(Peer peer, const Ray<T>& ray, Grid grid, std::uint64_t cap, EntryCallback<T> callback,
                     void* context);
/// NanoVDB's version, "NanoVDB X.Y.Z".
extern const char* const nanovdb_library;

}  // namespace celldda::peers
