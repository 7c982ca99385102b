// Calls a function template instantiated at compile-time block level 0..max_peer_level with
// the run-time level: the DDAs take their block size as a template argument.
#pragma once

#include <utility>

#include "celldda_peers/peers.hpp"

namespace celldda::peers {

/// `call(std::integral_constant<int, L>{})` for L == level (level <= max_peer_level).
template <class Call, int... Levels>
decltype(auto) at_level(unsigned level, Call&& call, std::integer_sequence<int, Levels...>) {
  using Result = decltype(call(std::integral_constant<int, 0>{}));
  Result result{};
  ((level == static_cast<unsigned>(Levels) ? (void)(result = call(std::integral_constant<int, Levels>{})) : (void)0), ...);
  return result;
}

template <class Call>
decltype(auto) at_level(unsigned level, Call&& call) {
  return at_level(level, call, std::make_integer_sequence<int, max_peer_level + 1>{});
}

}  // namespace celldda::peers
