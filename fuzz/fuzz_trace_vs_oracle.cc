// libFuzzer target: exact mode against the oracle, at the chosen convention, level (0..31) and
// precision. Any difference in the rejection, the cut at the cap, the index list or a time
// (the oracle's exact time rounded once in the ray's precision) aborts after printing the ray
// in %a and both lists from the first difference.
#include <cstdint>
#include <cstdio>
#include <type_traits>
#include <vector>

#include "celldda/trace.hpp"
#include "celldda_oracle/oracle.hpp"
#include "celldda_oracle/rounding.hpp"
#include "fuzz_report.hpp"
#include "ray_decoder.hpp"

namespace {

constexpr std::size_t cap = 4096;

template <class T>
T round_to(const CGAL::Exact_rational& value) {
  if constexpr (std::is_same_v<T, float>)
    return celldda::oracle::round_to_float(value);
  else
    return celldda::oracle::round_to_double(value);
}

template <class T>
void check(const celldda::Ray<T>& ray, celldda::fuzz::Choices choices) {
  choices.mode = celldda::Mode::exact;  // the mode this target checks, whatever byte 0 chose
  std::vector<celldda::Entry<T>> got;
  const celldda::TraceResult result =
      celldda::trace(ray, choices.grid, celldda::Mode::exact, cap,
                     [&](const celldda::Entry<T>& e) { got.push_back(e); });
  const celldda::oracle::Answer expected = celldda::oracle::trace(ray, choices.grid, cap);
  if (result.error != expected.error) {
    std::fprintf(stderr, "library: %s, oracle: %s\n", celldda::describe(result.error),
                 celldda::describe(expected.error));
    celldda::fuzz::fail(ray, choices, "the rejections differ");
  }
  if (result.truncated != expected.truncated)
    celldda::fuzz::fail(ray, choices, "the cuts at the cap differ");
  const std::size_t n = got.size() > expected.entries.size() ? got.size() : expected.entries.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i < got.size() && i < expected.entries.size()) {
      const auto& e = expected.entries[i];
      if (got[i].ijk == e.ijk && got[i].t_enter == round_to<T>(e.t_enter) &&
          got[i].t_exit == round_to<T>(e.t_exit))
        continue;
    }
    std::fprintf(stderr, "first difference at entry %zu (library %zu entries, oracle %zu)\n", i,
                 got.size(), expected.entries.size());
    for (std::size_t j = i; j < got.size() && j < i + 8; ++j)
      std::fprintf(stderr, "  library %d %d %d %a %a\n", got[j].ijk[0], got[j].ijk[1],
                   got[j].ijk[2], double(got[j].t_enter), double(got[j].t_exit));
    for (std::size_t j = i; j < expected.entries.size() && j < i + 8; ++j) {
      const auto& e = expected.entries[j];
      std::fprintf(stderr, "  oracle  %d %d %d %a %a\n", e.ijk[0], e.ijk[1], e.ijk[2],
                   double(round_to<T>(e.t_enter)), double(round_to<T>(e.t_exit)));
    }
    celldda::fuzz::fail(ray, choices, "the lists differ");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  celldda::fuzz::decode(data, size, [](const auto& ray, const celldda::fuzz::Choices& choices) {
    check(ray, choices);
  });
  return 0;
}
