// The `depbench` binary as a user runs it: exit codes, one-line errors, run folders.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/common/test_dir.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = depbench::test::FreshTestDir("depbench_cli");
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result Run(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = std::string(DEPBENCH_CLI) + " " + args + " > " + out.string() +
                            " 2> " + err.string();
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = Slurp(out);
    r.err = Slurp(err);
    return r;
  }

  std::string Scenario(const std::string& name) const {
    return std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
  }

  fs::path dir_;
};

TEST_F(Cli, ListPlannersNamesEveryPlannerOnALine) {
  const Result r = Run("list-planners");
  EXPECT_EQ(r.code, 0);
  for (const char* name : {"direct", "dep", "vph", "vph_noclip"}) {
    EXPECT_NE(("\n" + r.out).find(std::string("\n") + name + " "), std::string::npos) << r.out;
  }
}

TEST_F(Cli, RunWritesTheRunFolderAndExitsZero) {
  const fs::path out = dir_ / "run";
  const Result r = Run("run " + Scenario("open_field") + " --planner direct --no-png --out " +
                       out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"run.json", "trajectory.csv", "cycles.json", "scenario.yaml"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const auto j = nlohmann::json::parse(Slurp(out / "run.json"));
  EXPECT_EQ(j.at("scenario"), "open_field");
  EXPECT_EQ(j.at("planner"), "direct");
  EXPECT_EQ(j.at("outcome"), "success");
  EXPECT_EQ(j.at("seed"), 1);
  EXPECT_EQ(j.at("trajectory_hash").get<std::string>().size(), 16u);
  for (const char* k : {"time_s", "path_length_m", "collisions", "shortest_path_m",
                        "path_efficiency", "min_clearance_m"}) {
    EXPECT_TRUE(j.at("metrics").contains(k)) << k;
  }
  EXPECT_TRUE(j.at("config").contains("lidar"));
}

TEST_F(Cli, SameSeedSameBytesAndANonEmptyFolderIsNotOverwritten) {
  const std::string base = "run " + Scenario("single_obstacle") + " --planner dep --no-png --seed 3";
  ASSERT_EQ(Run(base + " --out " + (dir_ / "a").string()).code, 0);
  ASSERT_EQ(Run(base + " --out " + (dir_ / "b").string()).code, 0);
  EXPECT_EQ(Slurp(dir_ / "a" / "trajectory.csv"), Slurp(dir_ / "b" / "trajectory.csv"));
  const auto a = nlohmann::json::parse(Slurp(dir_ / "a" / "run.json"));
  const auto b = nlohmann::json::parse(Slurp(dir_ / "b" / "run.json"));
  EXPECT_EQ(a.at("trajectory_hash"), b.at("trajectory_hash"));
  EXPECT_EQ(a.at("metrics"), b.at("metrics"));
  // Again into "a" without --force: refused, and the old result is untouched.
  const std::string before = Slurp(dir_ / "a" / "run.json");
  const Result again = Run(base + " --out " + (dir_ / "a").string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(Slurp(dir_ / "a" / "run.json"), before);
}

TEST_F(Cli, BadInputIsOneLineAndExitTwo) {
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad) << "name: x\ngoal: {x: 3, y: 0}\nlidar:\n  beams: 0\n";
  const Result r = Run("run " + bad.string() + " --planner direct --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":4:10: lidar.beams"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));

  EXPECT_EQ(Run("run " + Scenario("open_field") + " --planner nosuch").code, 2);
  EXPECT_EQ(Run("run " + Scenario("open_field") + " --set lidar.beams=0").code, 2);
  EXPECT_EQ(Run("run " + Scenario("open_field") + " --set dep.w_angel=0").code, 2);
  EXPECT_EQ(Run("run").code, 2);  // missing positional argument
  EXPECT_EQ(Run("nosuchcommand").code, 2);
}

TEST_F(Cli, ValidateSaysWhichFilesAreBad) {
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad) << "name: x\ngoal: {x: 3, y: 0}\nlidar: {beems: 10}\n";
  const Result ok = Run("validate " + Scenario("open_field") + " " + Scenario("u_shape"));
  EXPECT_EQ(ok.code, 0) << ok.err;
  const Result r = Run("validate " + Scenario("open_field") + " " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean 'beams'"), std::string::npos) << r.err;
}

TEST_F(Cli, HelpDocumentsTheCommands) {
  const Result r = Run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* c : {"run", "suite", "check", "generate", "validate", "render", "bench",
                        "list-planners"}) {
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  }
}

}  // namespace
