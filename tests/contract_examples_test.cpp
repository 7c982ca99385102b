// The contract's worked examples (tests/data/contract, copied from the contract's
// contract-cases/): the library's answers, printed in the trace format, must equal the
// expected files line for line, in both conventions and both precisions.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "celldda/trace_text.hpp"
#include "support/trace_list.hpp"

namespace celldda {
namespace {

std::string read_without_comments(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::string text, line;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) text += line + "\n";
  return text;
}

// Every ray of rays.txt through the library, printed by the shared printer.
template <class T>
std::string trace_examples(Convention convention, text::Precision precision) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  std::ifstream in(CELLDDA_CONTRACT_DIR "/rays.txt");
  std::string line;
  std::array<double, 8> values{};
  std::uint64_t n = 0;
  while (std::getline(in, line)) {
    if (text::parse_line(line.c_str(), precision, values) != text::LineKind::ray) continue;
    const auto traced = testing::trace_list(text::to_ray<T>(values), Grid{convention, 0});
    EXPECT_EQ(traced.result.error, RayError::none) << "ray " << n;
    text::print_header(out, n++, traced.entries.size(), traced.result.truncated);
    for (const Entry<T>& e : traced.entries) text::print_entry(out, e.ijk, e.t_enter, e.t_exit);
  }
  std::fclose(out);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

TEST(ContractExamples, CellDouble) {
  EXPECT_EQ(trace_examples<double>(Convention::cell, text::Precision::float64),
            read_without_comments(CELLDDA_CONTRACT_DIR "/expected-cell-double.txt"));
}

TEST(ContractExamples, CellFloat) {
  EXPECT_EQ(trace_examples<float>(Convention::cell, text::Precision::float32),
            read_without_comments(CELLDDA_CONTRACT_DIR "/expected-cell-float.txt"));
}

TEST(ContractExamples, NodeDouble) {
  EXPECT_EQ(trace_examples<double>(Convention::node, text::Precision::float64),
            read_without_comments(CELLDDA_CONTRACT_DIR "/expected-node-double.txt"));
}

TEST(ContractExamples, NodeFloat) {
  EXPECT_EQ(trace_examples<float>(Convention::node, text::Precision::float32),
            read_without_comments(CELLDDA_CONTRACT_DIR "/expected-node-float.txt"));
}

}  // namespace
}  // namespace celldda
