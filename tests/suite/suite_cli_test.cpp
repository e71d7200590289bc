// End-to-end: the real depbench binary runs small suites (short time limits, few trials).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "report/atomic_file.h"
#include "report/suite_summary.h"

namespace depbench::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 2 planners x 2 families x 4 trials = 16 runs of at most 25 simulated seconds.
const char* kSuite = R"(name: small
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

class SuiteCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("depbench_suite_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    suite_ = (dir_ / "small.yaml").string();
    std::ofstream(suite_) << kSuite;
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Cli(const std::string& args) {
    const std::string cmd = std::string(DEPBENCH_CLI) + " " + args + " > " +
                            (dir_ / "stdout.txt").string() + " 2> " + (dir_ / "stderr.txt").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string Stderr() {
    std::string s;
    ReadFile((dir_ / "stderr.txt").string(), &s, nullptr);
    return s;
  }
  json Summary(const std::string& out) {
    std::string text;
    EXPECT_TRUE(ReadFile((dir_ / out / "summary.json").string(), &text, nullptr));
    return json::parse(text);
  }
  // trajectory_hash of every run file, keyed by its path under runs/.
  std::map<std::string, std::string> Hashes(const std::string& out) {
    std::map<std::string, std::string> h;
    for (const auto& e : fs::recursive_directory_iterator(dir_ / out / "runs")) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name.rfind("trial_", 0) != 0) continue;
      std::string text;
      ReadFile(e.path().string(), &text, nullptr);
      const json j = json::parse(text);  // throws (fails the test) on a half-written file
      h[fs::relative(e.path(), dir_ / out).string()] = j.value("trajectory_hash", "none");
    }
    return h;
  }

  fs::path dir_;
  std::string suite_;
};

TEST_F(SuiteCli, ThreadCountDoesNotChangeResults) {
  ASSERT_EQ(Cli("suite " + suite_ + " -j 1 --no-png --out " + (dir_ / "j1").string()), 0) << Stderr();
  ASSERT_EQ(Cli("suite " + suite_ + " -j 2 --no-png --out " + (dir_ / "j2").string()), 0) << Stderr();
  const json a = Summary("j1"), b = Summary("j2");
  EXPECT_EQ(a["runs"], 16);
  EXPECT_EQ(a["groups"].size(), 4u);
  EXPECT_EQ(WithoutTiming(a).dump(), WithoutTiming(b).dump());
  EXPECT_EQ(Hashes("j1"), Hashes("j2"));
  // The timing figures are there, only kept apart.
  EXPECT_TRUE(a["groups"][0]["cpu"].contains("planner_us_median"));
  for (const char* f : {"summary.md", "summary.csv", "report.html"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "j1" / f)) << f;
  }
}

TEST_F(SuiteCli, NonEmptyOutputNeedsResumeOrForce) {
  const std::string out = (dir_ / "o").string();
  fs::create_directories(out);
  std::ofstream(out + "/keep.txt") << "x";
  EXPECT_EQ(Cli("suite " + suite_ + " --no-png --out " + out), 2);
  EXPECT_NE(Stderr().find("folder is not empty"), std::string::npos) << Stderr();
  // A bad suite file is exit 2 with file:line:column.
  std::ofstream(dir_ / "bad.yaml") << "scenarios: [{family: u_shape}]\nplanners: [dpe]\n";
  EXPECT_EQ(Cli("suite " + (dir_ / "bad.yaml").string() + " --out " + (dir_ / "b").string()), 2);
  EXPECT_NE(Stderr().find("bad.yaml:2:12: planners[0].planner:"), std::string::npos) << Stderr();
}

TEST_F(SuiteCli, KilledSuiteResumesToTheSameSummary) {
  ASSERT_EQ(Cli("suite " + suite_ + " -j 1 --no-png --out " + (dir_ / "whole").string()), 0)
      << Stderr();

  const fs::path out = dir_ / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = out.string();
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(DEPBENCH_CLI, DEPBENCH_CLI, "suite", suite_.c_str(), "-j", "2", "--no-png", "--out",
            o.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once at least 4 of the 16 run files exist.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  auto written = [&]() {
    int n = 0;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(out / "runs", ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.rfind("trial_", 0) == 0 && it->path().extension() == ".json") ++n;
    }
    return n;
  };
  while (written() < 4 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the suite finished before it could be killed";
  const int before = written();
  EXPECT_GE(before, 4);
  EXPECT_LT(before, 16);
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  // Without --resume the folder is refused; with it the suite completes.
  EXPECT_EQ(Cli("suite " + suite_ + " -j 2 --no-png --out " + out.string()), 2);
  ASSERT_EQ(Cli("suite " + suite_ + " -j 2 --no-png --resume --out " + out.string()), 0) << Stderr();
  EXPECT_EQ(WithoutTiming(Summary("whole")).dump(), WithoutTiming(Summary("killed")).dump());
  EXPECT_EQ(Hashes("whole"), Hashes("killed"));
  // No temporary or half-written file is left anywhere.
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace depbench::report
