// The fixture of the end-to-end suite tests: a fresh folder holding a small suite file, and
// the real depbench binary run on it with its stdout and stderr kept in files there.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "report/atomic_file.h"
#include "tests/common/test_dir.h"

namespace depbench::test {

/// ci.yaml's shape at a small size: 2 planners x (2 families x 4 trials) = 16 runs of at most
/// 25 simulated seconds, jitter and noise on.
inline constexpr const char* kSmallSuite = R"(name: small
seed: 11
trials: 4
scenarios:
  - family: clutter
    params: {count: [3, 6], time_limit: 25}
  - family: l_corridor
    params: {width: [1.8, 2.2], leg1_length: 3, leg2_length: 2.5, time_limit: 25}
planners:
  - dep
  - {label: vph_fast, planner: vph}
vary:
  start: {x: 0.05, y: 0.05, theta: 0.05}
  obstacles: {x: 0.05, y: 0.05}
)";

class SmallSuiteCli : public FreshDirTest {
 protected:
  /// `prefix` names the test folder (FreshTestDir).
  explicit SmallSuiteCli(std::string prefix) : FreshDirTest(std::move(prefix)) {}

  void SetUp() override {
    FreshDirTest::SetUp();
    suite_ = (dir_ / "small.yaml").string();
    std::ofstream(suite_) << kSmallSuite;
  }

  /// Runs `depbench ARGS`; its exit code, or -1 when it did not exit.
  int Cli(const std::string& args) {
    // timeout(1): a command that hangs fails its test (exit 124) instead of stalling ctest.
    const std::string cmd = "timeout 120 " + std::string(DEPBENCH_CLI) + " " + args + " > " +
                            (dir_ / "stdout.txt").string() + " 2> " + (dir_ / "stderr.txt").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  /// What the last Cli() call wrote to stderr.
  std::string Stderr() const {
    std::string s;
    report::ReadFile((dir_ / "stderr.txt").string(), &s, nullptr);
    return s;
  }

  std::string suite_;  // the small suite's file
};

}  // namespace depbench::test
