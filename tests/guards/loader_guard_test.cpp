// Loader findings of the fuzzers, kept as regressions.
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario.h"
#include "sim/scenario_io.h"

namespace depbench::sim {
namespace {

TEST(LoaderGuard, MultiLineKeyGivesAOneLineMessage) {
  // The key 'nam<blank line>e' is "nam\ne" (a blank line in a quoted scalar folds to one
  // newline); the message must show it escaped, on one line, at the key scalar, 3:3 (after "? ").
  Scenario s;
  std::string error;
  const std::string path =
      std::string(DEPBENCH_SOURCE_DIR) + "/tests/data/guards/multiline_unknown_key.yaml";
  ASSERT_FALSE(LoadScenarioFile(path, &s, &error));
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_NE(error.find(":3:3: nam\\ne: unknown key"), std::string::npos) << error;
}

}  // namespace
}  // namespace depbench::sim
