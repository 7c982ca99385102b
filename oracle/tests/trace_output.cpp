#include "trace_output.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "celldda/ray_error.hpp"
#include "celldda_oracle/oracle.hpp"

namespace celldda::oracle_test {

std::string trace_text(const std::vector<RayLine>& rays, Grid grid, text::Precision precision,
                       std::size_t max_entries) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  if (out == nullptr) throw std::runtime_error("open_memstream failed");
  for (std::size_t n = 0; n < rays.size(); ++n) {
    if (!rays[n].readable) {
      text::print_error(out, n, text::unreadable_reason);
      continue;
    }
    const oracle::Answer answer = oracle::trace(rays[n].values, grid, max_entries);
    if (answer.error != RayError::none) {
      text::print_error(out, n, describe(answer.error));
      continue;
    }
    text::print_header(out, n, answer.entries.size(), answer.truncated);
    for (const oracle::ExactEntry& entry : answer.entries) {
      if (precision == text::Precision::float32) {
        text::print_entry(out, entry.ijk, oracle::round_to_float(entry.t_enter),
                          oracle::round_to_float(entry.t_exit));
      } else {
        text::print_entry(out, entry.ijk, oracle::round_to_double(entry.t_enter),
                          oracle::round_to_double(entry.t_exit));
      }
    }
  }
  std::fclose(out);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

}  // namespace celldda::oracle_test
