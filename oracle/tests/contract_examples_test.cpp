// The worked examples of docs/contract.md (tests/data/contract): the oracle must reproduce
// every expected output exactly, in both conventions and both precisions.
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "ray_file.hpp"
#include "trace_output.hpp"

namespace {

using celldda::Convention;
using celldda::Grid;
using celldda::text::Precision;
using namespace celldda::oracle_test;

struct Example {
  Convention convention;
  Precision precision;
  const char* expected;
};

// Names the example in test output, instead of its bytes.
void PrintTo(const Example& example, std::ostream* out) { *out << example.expected; }

class ContractExamples : public testing::TestWithParam<Example> {};

TEST_P(ContractExamples, ReproducedExactly) {
  const Example& example = GetParam();
  const std::string dir = CELLDDA_CONTRACT_DATA_DIR;
  const auto rays = read_ray_file(dir + "/rays.txt", example.precision);
  ASSERT_FALSE(rays.empty());
  EXPECT_EQ(trace_text(rays, Grid{example.convention, 0}, example.precision, 1000000),
            read_without_comments(dir + "/" + example.expected));
}

INSTANTIATE_TEST_SUITE_P(
    AllFour, ContractExamples,
    testing::Values(Example{Convention::cell, Precision::float64, "expected-cell-double.txt"},
                    Example{Convention::cell, Precision::float32, "expected-cell-float.txt"},
                    Example{Convention::node, Precision::float64, "expected-node-double.txt"},
                    Example{Convention::node, Precision::float32, "expected-node-float.txt"}),
    [](const testing::TestParamInfo<Example>& example) {
      // "expected-cell-double.txt" -> "cell_double"
      std::string name = example.param.expected;
      name = name.substr(9, name.size() - 13);
      name[name.find('-')] = '_';
      return name;
    });

}  // namespace
