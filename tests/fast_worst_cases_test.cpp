// Fast mode on its worst cases (data/fast_worst_cases.txt, CORE-MATH style: a file of hard
// inputs in hex floats, its header saying how they were found): crossings within an ulp or two
// of t0 or t1, whose approximate times fall outside [t0, t1] unless clamped. Each ray is
// replayed bit for bit; fast mode must keep the range promises (support/range_check.hpp) and
// exact mode's end cells, and the crossing must really sit on t0 or t1 in fast mode's list
// (else the case no longer tests its edge). A failure prints the inputs and both lists in %a.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/range_check.hpp"
#include "support/trace_list.hpp"

namespace celldda {
namespace {

struct WorstCase {
  int line = 0;
  std::string precision;  // "double" or "float"
  Convention convention = Convention::cell;
  double values[8] = {};
};

std::vector<WorstCase> read_worst_cases() {
  const std::string path = std::string(CELLDDA_TEST_DATA_DIR) + "/fast_worst_cases.txt";
  std::ifstream file(path);
  EXPECT_TRUE(file) << "cannot read " << path;
  std::vector<WorstCase> cases;
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    WorstCase c;
    c.line = number;
    std::string convention;
    fields >> c.precision >> convention;
    c.convention = convention == "node" ? Convention::node : Convention::cell;
    for (double& v : c.values) {
      std::string hex;
      fields >> hex;
      v = std::strtod(hex.c_str(), nullptr);
    }
    EXPECT_TRUE(fields && (c.precision == "double" || c.precision == "float") &&
                (convention == "cell" || convention == "node"))
        << path << ":" << number << ": not a worst case: " << line;
    cases.push_back(c);
  }
  return cases;
}

template <class T>
void replay(const WorstCase& c) {
  Ray<T> ray;
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = static_cast<T>(c.values[a]);
    ray.direction[a] = static_cast<T>(c.values[3 + a]);
  }
  ray.t0 = static_cast<T>(c.values[6]);
  ray.t1 = static_cast<T>(c.values[7]);
  const Grid grid{c.convention, 0};
  const auto fast = testing::trace_list(ray, grid, Mode::fast);
  const auto exact = testing::trace_list(ray, grid, Mode::exact);
  const auto show = [&] {
    return "line " + std::to_string(c.line) + ": " + c.precision + " " +
           (c.convention == Convention::cell ? "cell" : "node") + " ray " +
           testing::ray_text(ray) + "\nfast:\n" + testing::to_text(fast.entries) + "exact:\n" +
           testing::to_text(exact.entries);
  };
  ASSERT_EQ(fast.result.error, RayError::none) << show();
  ASSERT_FALSE(fast.result.truncated || exact.result.truncated) << show();
  const std::string problem = testing::range_problem(ray, fast.entries);
  EXPECT_EQ(problem, "") << show();
  EXPECT_EQ(fast.entries.front().ijk, exact.entries.front().ijk) << "start cell\n" << show();
  EXPECT_EQ(fast.entries.back().ijk, exact.entries.back().ijk) << "end cell\n" << show();
  if (problem.empty()) {
    EXPECT_TRUE(testing::crossing_on_an_end(ray, fast.entries)) << "no edge\n" << show();
  }
}

TEST(FastWorstCases, TimesStayInsideTheRange) {
  int doubles = 0, floats = 0;
  for (const WorstCase& c : read_worst_cases()) {
    if (c.precision == "double") {
      replay<double>(c);
      ++doubles;
    } else {
      replay<float>(c);
      ++floats;
    }
  }
  // The file is what it says: both precisions, and the double cases that need the clamp.
  EXPECT_GE(doubles, 20);
  EXPECT_GE(floats, 5);
}

}  // namespace
}  // namespace celldda
