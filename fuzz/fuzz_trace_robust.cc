// libFuzzer target: any input in the chosen mode, convention, precision and requested level
// (above 31 too) must trace without a crash, undefined behaviour or hang (the cap bounds every
// mode), and answer as the contract says: an invalid ray is rejected before any entry with the
// reason the oracle gives, a valid one gets at least one entry and at most the cap, entering
// at t0 and, unless cut, exiting at t1.
#include <cstdint>
#include <cstring>

#include "celldda/trace.hpp"
#include "celldda_oracle/oracle.hpp"
#include "fuzz_report.hpp"
#include "ray_decoder.hpp"

namespace {

constexpr std::uint64_t cap = 4096;

template <class T>
void check(const celldda::Ray<T>& ray, const celldda::fuzz::Choices& choices) {
  using celldda::fuzz::fail;
  const celldda::Grid grid{choices.grid.convention, choices.requested_level};
  std::uint64_t entries = 0;
  bool ends_right = true;
  T last_exit = 0;
  const celldda::TraceResult result =
      celldda::trace(ray, grid, choices.mode, cap, [&](const celldda::Entry<T>& e) {
        if (entries == 0 && !(e.t_enter == ray.t0)) ends_right = false;
        last_exit = e.t_exit;
        ++entries;
      });
  // The oracle takes levels up to max_level only; above it the rejection is the level's.
  const celldda::RayError expected = grid.level > celldda::max_level
                                         ? celldda::RayError::level_out_of_range
                                         : celldda::oracle::trace(ray, grid, 1).error;
  if (result.error != expected) fail(ray, choices, "the library and the oracle reject differently");
  if (std::strcmp(celldda::describe(result.error), "unknown") == 0)
    fail(ray, choices, "a rejection without a reason");
  if (entries != result.entries)
    fail(ray, choices, "the entry count is not the number of sink calls");
  if (result.error != celldda::RayError::none) {
    if (entries != 0 || result.truncated) fail(ray, choices, "a rejected ray got entries");
    return;
  }
  if (entries == 0) fail(ray, choices, "a valid ray got a silent empty answer");
  if (entries > cap || (result.truncated && entries != cap))
    fail(ray, choices, "the cap was not kept");
  if (!ends_right) fail(ray, choices, "the first entry does not enter at t0");
  if (!result.truncated && !(last_exit == ray.t1))
    fail(ray, choices, "the last entry does not exit at t1");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  celldda::fuzz::decode(data, size, [](const auto& ray, const celldda::fuzz::Choices& choices) {
    check(ray, choices);
  });
  return 0;
}
