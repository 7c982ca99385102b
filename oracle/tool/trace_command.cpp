#include "trace_command.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include <gmp.h>

#include "celldda/ray_error.hpp"
#include "celldda/trace_text.hpp"
#include "celldda_oracle/oracle.hpp"

namespace celldda::oracle_tool {
namespace {

/// Prints one entry with its times rounded to the traced precision, or exact with --exact.
void print_entry(const oracle::ExactEntry& entry, const TraceOptions& options) {
  if (options.exact) {
    gmp_printf("%d %d %d %Zd/%Zd %Zd/%Zd\n", entry.ijk[0], entry.ijk[1], entry.ijk[2],
               mpq_numref(entry.t_enter.get_mpq_t()), mpq_denref(entry.t_enter.get_mpq_t()),
               mpq_numref(entry.t_exit.get_mpq_t()), mpq_denref(entry.t_exit.get_mpq_t()));
  } else if (options.precision == text::Precision::float32) {
    text::print_entry(stdout, entry.ijk, oracle::round_to_float(entry.t_enter),
                      oracle::round_to_float(entry.t_exit));
  } else {
    text::print_entry(stdout, entry.ijk, oracle::round_to_double(entry.t_enter),
                      oracle::round_to_double(entry.t_exit));
  }
}

/// Traces every line of `in`, numbering rays from `next_ray`; false when any ray was
/// rejected, cut or unreadable.
bool trace_stream(std::istream& in, const TraceOptions& options, std::uint64_t& next_ray) {
  bool all_whole = true;
  std::string line;
  std::array<double, 8> values{};
  while (std::getline(in, line)) {
    const text::LineKind kind = text::parse_line(line.c_str(), options.precision, values);
    if (kind == text::LineKind::skip) continue;
    const std::uint64_t n = next_ray++;
    if (kind == text::LineKind::unreadable) {
      text::print_error(stdout, n, text::unreadable_reason);
      all_whole = false;
      continue;
    }
    const oracle::Answer answer = oracle::trace(values, options.grid, options.max_cells);
    if (answer.error != RayError::none) {
      text::print_error(stdout, n, describe(answer.error));
      all_whole = false;
      continue;
    }
    text::print_header(stdout, n, answer.entries.size(), answer.truncated);
    for (const oracle::ExactEntry& entry : answer.entries) print_entry(entry, options);
    all_whole = all_whole && !answer.truncated;
  }
  return all_whole;
}

}  // namespace

int run_trace(const TraceOptions& options) {
  // Open every file first, so that a wrong name stops the run before any output.
  std::vector<std::unique_ptr<std::ifstream>> files;
  for (const std::string& input : options.inputs) {
    if (input == "-") {
      files.push_back(nullptr);  // standard input
      continue;
    }
    auto file = std::make_unique<std::ifstream>(input);
    if (!*file) {
      std::fprintf(stderr, "celldda-oracle trace: cannot open '%s'\n", input.c_str());
      return 2;
    }
    files.push_back(std::move(file));
  }
  if (files.empty()) files.push_back(nullptr);

  std::ios::sync_with_stdio(false);
  std::uint64_t next_ray = 0;
  bool all_whole = true;
  for (const auto& file : files) {
    std::istream& in = file ? static_cast<std::istream&>(*file) : std::cin;
    all_whole = trace_stream(in, options, next_ray) && all_whole;
  }
  std::fflush(stdout);
  return all_whole ? 0 : 1;
}

}  // namespace celldda::oracle_tool
