// The names the text format and the tool print: every RayError and Mode has its own, a value
// outside the enumeration (any uint8_t is a valid value of these enums) is named "unknown",
// and parse_mode reads back exactly the names mode_name writes.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "celldda/trace.hpp"

namespace celldda {
namespace {

TEST(EnumNames, EveryRejectionReasonHasItsOwnName) {
  const RayError reasons[] = {RayError::none, RayError::non_finite, RayError::zero_direction,
                              RayError::reversed_range, RayError::index_out_of_range,
                              RayError::level_out_of_range};
  std::set<std::string> names;
  for (RayError reason : reasons) names.insert(describe(reason));
  EXPECT_EQ(names.size(), std::size(reasons));
  EXPECT_EQ(names.count("unknown"), 0u);
  // Each reason's words name its own cause (the tool and the text format print them).
  EXPECT_STREQ(describe(RayError::none), "none");
  EXPECT_STREQ(describe(RayError::non_finite), "non-finite input");
  EXPECT_STREQ(describe(RayError::zero_direction), "zero direction");
  EXPECT_STREQ(describe(RayError::reversed_range), "t0 greater than t1");
  EXPECT_STREQ(describe(RayError::index_out_of_range), "index outside the 32-bit range");
  EXPECT_STREQ(describe(RayError::level_out_of_range), "block level above 31");
  EXPECT_STREQ(describe(static_cast<RayError>(200)), "unknown");
}

TEST(EnumNames, ModeNamesReadBack) {
  for (Mode mode : {Mode::exact, Mode::seed, Mode::fast}) {
    Mode read = mode == Mode::exact ? Mode::fast : Mode::exact;
    ASSERT_TRUE(parse_mode(mode_name(mode), read)) << mode_name(mode);
    EXPECT_EQ(read, mode);
  }
  EXPECT_STREQ(mode_name(static_cast<Mode>(200)), "unknown");
  Mode untouched = Mode::seed;
  EXPECT_FALSE(parse_mode("unknown", untouched));
  EXPECT_FALSE(parse_mode("Exact", untouched));
  EXPECT_EQ(untouched, Mode::seed);
}

}  // namespace
}  // namespace celldda
