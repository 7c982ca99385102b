// The property tests' main. RapidCheck reads its settings from RC_PARAMS, later keys winning;
// this puts a fixed seed and the default case count in front of whatever the caller set, so
// a plain run is reproducible (RapidCheck's own default seed is random) and RC_PARAMS still
// overrides either: RC_PARAMS="max_success=5000" for a campaign, "seed=N" for other rays,
// "reproduce=..." (printed after a failure) to replay one. RapidCheck prints the seed it used.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace {

constexpr const char* default_params = "seed=20240611 max_success=1000";

}  // namespace

int main(int argc, char** argv) {
  std::string params = default_params;
  if (const char* caller = std::getenv("RC_PARAMS")) params = params + " " + caller;
  setenv("RC_PARAMS", params.c_str(), 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
