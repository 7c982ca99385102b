// The hard rays of oracle/cases/ (each file a list of rays, each after a '#' line saying why
// it is hard), in both conventions and precisions and at several levels: every one is traced
// in double and passes the geometric check. Read in float, some become invalid (directions
// that flush to zero, reaches beyond int32) and are rejected; the others pass the check.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "celldda_oracle/oracle.hpp"
#include "ray_file.hpp"
#include "traversal_check.hpp"

namespace {

using celldda::Convention;
using celldda::Grid;
using celldda::text::Precision;
using namespace celldda::oracle_test;

std::vector<std::string> case_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(CELLDDA_ORACLE_CASES_DIR)) {
    if (entry.path().extension() == ".txt") files.push_back(entry.path().string());
  }
  return files;
}

TEST(Cases, EveryHardRayPassesTheGeometricCheck) {
  const auto files = case_files();
  ASSERT_FALSE(files.empty()) << "no cases in " << CELLDDA_ORACLE_CASES_DIR;
  std::size_t traced = 0;
  for (const std::string& file : files) {
    for (Precision precision : {Precision::float64, Precision::float32}) {
      for (const RayLine& ray : read_ray_file(file, precision)) {
        ASSERT_TRUE(ray.readable) << file << ": " << ray.why;
        for (Convention convention : {Convention::cell, Convention::node}) {
          for (unsigned level : {0u, 1u, 3u, 12u, 31u}) {
            const Grid grid{convention, level};
            const auto answer = celldda::oracle::trace(ray.values, grid, 1000000);
            const std::string where = file +
                                      (precision == Precision::float32 ? " float " : " double ") +
                                      (convention == Convention::cell ? "cell" : "node") +
                                      " level " + std::to_string(level) + ": " + ray.why;
            if (precision == Precision::float32 && answer.error != celldda::RayError::none) {
              continue;
            }
            ASSERT_EQ(answer.error, celldda::RayError::none) << where;
            ASSERT_FALSE(answer.truncated) << where;
            for (const std::string& problem : check_traversal(ray.values, grid, answer)) {
              ADD_FAILURE() << where << ": " << problem;
            }
            ++traced;
          }
        }
      }
    }
  }
  EXPECT_GT(traced, 0u);
}

}  // namespace
