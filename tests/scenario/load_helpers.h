// Loading scenario text in the scenario tests: the file is called "t.yaml" in every message.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "sim/scenario_io.h"

namespace depbench::sim::testing {

/// The scenario `yaml` describes; the test fails (with the message) if it does not load.
inline Scenario LoadOk(const std::string& yaml) {
  Scenario s;
  std::string error;
  EXPECT_TRUE(LoadScenarioString(yaml, "t.yaml", &s, &error)) << error;
  return s;
}

/// The one-line message `yaml` is refused with; the test fails if it loads.
inline std::string LoadError(const std::string& yaml) {
  Scenario s;
  std::string error;
  EXPECT_FALSE(LoadScenarioString(yaml, "t.yaml", &s, &error)) << yaml;
  return error;
}

}  // namespace depbench::sim::testing
