// Reading ray files (contract section 5 input) in the oracle's tests.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "celldda/trace_text.hpp"

namespace celldda::oracle_test {

/// One ray line of a file, with the '#' line above it that says why it is there.
struct RayLine {
  std::string why;
  std::array<double, 8> values{};
  bool readable = false;  ///< false for a line that parse_line calls unreadable
};

/// The rays of `path`, read in `precision`, in order. Throws std::runtime_error when the file
/// cannot be opened.
std::vector<RayLine> read_ray_file(const std::string& path, text::Precision precision);

/// The text of `path` without its '#' lines (the expected-output files carry a header).
std::string read_without_comments(const std::string& path);

}  // namespace celldda::oracle_test
