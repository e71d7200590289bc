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

class Cli : public depbench::test::FreshDirTest {
 protected:
  Cli() : FreshDirTest("depbench_cli") {}

  Result Run(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    // timeout(1): a hang or a runaway fails the test instead of stalling ctest.
    const std::string cmd = "timeout 120 " + std::string(DEPBENCH_CLI) + " " + args + " > " + out.string() +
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

// Issue 12: values every key's range allowed, that aborted the process inside Box2D or the
// runner (exit 134); now exit 2 with one line.
TEST_F(Cli, ValuesThatAbortedAreRefusedWithOneLine) {
  for (const char* set : {"start.theta=1e39", "robot.castor_front_x=1e20", "physics.dt=1e-300",
                          "goal.x=1e9", "robot.mass=1e-45", "lidar.range_max=1e300"}) {
    const Result r = Run("run " + Scenario("open_field") + " --no-png --set " + set + " --out " +
                         (dir_ / "o").string());
    EXPECT_EQ(r.code, 2) << set << ": " << r.err;
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    EXPECT_EQ(r.err.rfind("depbench: --set " + key + ": " + key + ": must be ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o"));
  }
}

// Issue 12: --seed -1 wrapped to 2^64 - 1, larger seeds saturated, NaN passed the checks.
TEST_F(Cli, FlagsAreParsedStrictly) {
  const std::string run = "run " + Scenario("open_field") + " --planner direct --no-png";
  const struct {
    std::string flags;
    std::string message;
  } cases[] = {
      {"--seed -1", "depbench: --seed: must be a whole number in [0, 18446744073709551615], got '-1'"},
      {"--seed 18446744073709551616", "--seed: must be a whole number"},
      {"--seed 1.5", "--seed: must be a whole number"},
      {"--log-rate nan", "depbench: --log-rate: must be a number in [0.1, 1000] Hz, got 'nan'"},
      {"--log-rate 0", "--log-rate: must be a number in [0.1, 1000] Hz, got '0'"},
      {"--danger-distance nan", "--danger-distance: must be a number in [0, 2] m, got 'nan'"},
      {"--wall-budget -1", "--wall-budget: must be a number in [0, 1e+09] s, got '-1'"},
      {"--wall-budget inf", "--wall-budget: must be a number"},
  };
  for (const auto& c : cases) {
    const Result r = Run(run + " " + c.flags + " --out " + (dir_ / "o").string());
    EXPECT_EQ(r.code, 2) << c.flags;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.flags << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << c.flags;
  }
  const Result top = Run(run + " --seed 18446744073709551615 --out " + (dir_ / "top").string());
  ASSERT_EQ(top.code, 0) << top.err;
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir_ / "top" / "run.json")).at("seed").get<std::uint64_t>(),
            18446744073709551615ull);
  const Result gen = Run("generate u_shape --seed -1 --out " + (dir_ / "g.yaml").string());
  EXPECT_EQ(gen.code, 2);
  EXPECT_NE(gen.err.find("--seed: must be a whole number"), std::string::npos) << gen.err;
  const Result nan = Run("generate u_shape --set width=nan --out " + (dir_ / "g.yaml").string());
  EXPECT_EQ(nan.code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "g.yaml"));
}

TEST_F(Cli, RunHasTheSuitesWallBudget) {
  // 1 ns: the first check ends the run as "error"; the run still writes its folder.
  const Result r = Run("run " + Scenario("open_field") + " --planner direct --no-png "
                       "--wall-budget 1e-9 --out " + (dir_ / "o").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(Slurp(dir_ / "o" / "run.json"));
  EXPECT_EQ(j.at("outcome"), "error");
  EXPECT_EQ(j.at("message"), "wall-clock budget exceeded");
  // 0 is no budget: the same run reaches the goal.
  const Result none = Run("run " + Scenario("open_field") + " --planner direct --no-png "
                          "--wall-budget 0 --out " + (dir_ / "n").string());
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir_ / "n" / "run.json")).at("outcome"), "success");
}

// Issue 12: a scenario named ".." made `run` write into the folder above out/; a link inside
// an output folder was written through.
TEST_F(Cli, NoOutputLeavesItsFolder) {
  const fs::path dots = dir_ / "dots.yaml";
  std::ofstream(dots) << "name: \"..\"\ngoal: {x: 3, y: 0}\n";
  const Result r = Run("run " + dots.string() + " --planner direct --no-png");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("name: must be 1 to 100 of"), std::string::npos) << r.err;
  const fs::path out = dir_ / "o", outside = dir_ / "outside";
  fs::create_directories(out);
  fs::create_directories(outside);
  fs::create_directory_symlink(outside, out / "dep");
  const Result linked = Run("run " + Scenario("open_field") + " --planner dep,direct --no-png "
                            "--force --out " + out.string());
  EXPECT_EQ(linked.code, 2);
  EXPECT_NE(linked.err.find("o/dep: is a symbolic link"), std::string::npos) << linked.err;
  EXPECT_TRUE(fs::is_empty(outside));
}

// The help lists every family `generate` accepts (dynamic was missing), and each one runs.
TEST_F(Cli, GenerateHelpNamesEveryFamily) {
  const Result help = Run("generate --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("family (barn, clutter, dynamic, l_corridor or u_shape)"),
            std::string::npos)
      << help.out;
  EXPECT_NE(help.out.find("family TEXT REQUIRED        barn, clutter, dynamic, l_corridor or "
                          "u_shape"),
            std::string::npos)
      << help.out;
  const Result gen = Run("generate dynamic --seed 2 --out " + (dir_ / "d.yaml").string());
  EXPECT_EQ(gen.code, 0) << gen.err;
  EXPECT_TRUE(fs::exists(dir_ / "d.yaml"));
}

// A missing input file is one file:line:column line for render too, and a JSON input is not
// called a YAML file.
TEST_F(Cli, MissingInputFilesAreOneLineWithThePosition) {
  const std::string missing = (dir_ / "missing.json").string();
  const Result render = Run("render " + missing + " --out " + (dir_ / "r.png").string());
  EXPECT_EQ(render.code, 2);
  EXPECT_EQ(render.err, "depbench: " + missing + ":1:1: run: cannot open the file: No such file "
                        "or directory (allowed: a readable file)\n");
  const Result check = Run("check " + missing + " --baseline " + std::string(DEPBENCH_SOURCE_DIR) +
                           "/scenarios/baselines/ci.yaml");
  EXPECT_EQ(check.code, 2);
  EXPECT_EQ(check.err, "depbench: " + missing + ":1:1: summary: cannot open the file: No such "
                       "file or directory (allowed: a readable file)\n");
}

// A run.json that is not JSON is one line with the line and column of the first bad byte.
TEST_F(Cli, RenderOfInvalidRunJsonNamesTheLineAndColumn) {
  fs::create_directories(dir_ / "bad");
  const std::string path = (dir_ / "bad" / "run.json").string();
  {
    std::ofstream out(path);
    out << "{\n  \"scenario\": \"clutter\",\n  \"seed\": 1,,\n}\n";
  }
  const Result render = Run("render " + path + " --out " + (dir_ / "r.png").string());
  EXPECT_EQ(render.code, 2);
  EXPECT_EQ(render.err.rfind("depbench: " + path + ":3:13: not valid JSON: syntax error", 0), 0u)
      << render.err;
  EXPECT_EQ(std::count(render.err.begin(), render.err.end(), '\n'), 1) << render.err;
  EXPECT_FALSE(fs::exists(dir_ / "r.png"));
}

// render titles a suite's kept run with its label (trial_<k>.json beside the folder), as the
// suite's own pictures do; a run folder of `run` keeps the planner's name.
TEST_F(Cli, RenderTitlesASuiteRunWithItsLabel) {
  const fs::path plain = dir_ / "plain", kept = dir_ / "runs" / "direct.paper" / "open_field";
  ASSERT_EQ(Run("run " + Scenario("open_field") + " --planner direct --no-png --out " +
                plain.string()).code, 0);
  fs::create_directories(kept);
  fs::copy(plain, kept / "trial_0", fs::copy_options::recursive);
  const auto render = [&](const fs::path& run, const std::string& png) {
    const Result r = Run("render " + (run / "run.json").string() + " --out " + (dir_ / png).string());
    EXPECT_EQ(r.code, 0) << r.err;
    return Slurp(dir_ / png);
  };
  const std::string by_name = render(plain, "a.png");
  std::ofstream(kept / "trial_0.json") << R"({"label": "direct", "trial": 0})";
  EXPECT_EQ(render(kept / "trial_0", "b.png"), by_name);  // same title, same bytes
  std::ofstream(kept / "trial_0.json") << R"({"label": "direct.paper", "trial": 0})";
  EXPECT_NE(render(kept / "trial_0", "c.png"), by_name);  // only the title differs
}

TEST_F(Cli, HelpDocumentsTheCommands) {
  const Result r = Run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("3 I/O failure"), std::string::npos) << r.out;
  for (const char* c : {"run", "suite", "merge", "check", "generate", "validate", "render", "bench",
                        "list-planners"}) {
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  }
}

}  // namespace
