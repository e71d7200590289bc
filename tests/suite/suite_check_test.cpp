// What a suite is checked for before its first run (CheckSuite, shared by `suite` and
// `validate`), how much of it is built up front, safe names, output folders that hold links,
// and the resume fingerprint (issue 12).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "report/atomic_file.h"
#include "suites/runner.h"
#include "suites/suite_file.h"
#include "tests/common/test_dir.h"

namespace depbench::suites {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/suites";

Suite Load(const std::string& text) {
  Suite s;
  std::string error;
  EXPECT_TRUE(LoadSuiteString(text, "t.yaml", kScenarios, &s, &error)) << error;
  return s;
}

TEST(SuiteCheck, SuiteNamesMustBeSafeFileNames) {
  const std::string rest = "scenarios: [{family: u_shape}]\nplanners: [dep]\n";
  for (const char* name : {"\"\"", "\".\"", "\"..\"", "a/b"}) {
    Suite s;
    std::string error;
    EXPECT_FALSE(LoadSuiteString(std::string("name: ") + name + "\n" + rest, "t.yaml", kScenarios,
                                 &s, &error)) << name;
    EXPECT_NE(error.find("t.yaml:1:7: name: "), std::string::npos) << error;
  }
  // Without a name the file stem names the suite; a stem that is not a safe name is refused.
  Suite s;
  std::string error;
  EXPECT_FALSE(LoadSuiteString(rest, "my suite.yaml", kScenarios, &s, &error));
  EXPECT_NE(error.find("name: 'my suite' cannot name a folder"), std::string::npos) << error;
}

// Suites the loader accepts but whose instances cannot be built: `suite` refused them
// (its instances were built first) while `validate` called them valid. CheckSuite is now
// what both run.
TEST(SuiteCheck, InstancesThatCannotBeBuiltAreRefusedBeforeTheFirstRun) {
  const std::string planners = "planners: [dep]\n";
  struct Case {
    std::string scenarios;
    std::string fragment;
  };
  const Case cases[] = {
      {"[{family: u_shape, set: {lidar.beams: 0}}]",
       "scenario 'u_shape' trial 0: set: --set lidar.beams: lidar.beams: must be an integer in "
       "[1, 10000], got 0"},
      {"[{family: u_shape, set: {lidar.beems: 10}}]", "lidar.beems: unknown key"},
      {"[{family: u_shape, set: {physics.dt: 0.5}}]", "physics.dt: must be a number in"},
      {"[{family: u_shape, set: {controller.rate_hz: 1000}}]",
       "controller.rate_hz: must be at most the physics rate"},
      {"[{family: u_shape, set: {robot.castor_front_x: 5}}]",
       "robot.castor_front_x: must be in [-0.15, 0.65] m"},
      {"[{family: u_shape, set: {start.x: 5000}}]", "start.x: must be a number in [-1000, 1000]"},
      {"[{file: ../open_field.yaml, set: {world.bounds: {min: [-5, -5], max: [9, 9]}, "
       "world.obstacles: [{type: circle, center: [0.5, 0], radius: 0.2}]}}]",
       "world.obstacles[0]: overlaps the robot at the start pose"},
      {"[{family: u_shape, params: {time_limit: 0.01}}]", "time_limit"},
      // Ranges whose draws are fine but whose ends are not (the width must exceed the
      // robot's 0.8 m; leg 2 must exceed width / 2 + 0.6 m).
      {"[{family: u_shape, params: {width: [0.8, 3.0]}}]",
       "trial 0 with width = 0.8 (the low ends of their ranges)"},
      {"[{family: l_corridor, params: {width: [1.8, 6.8]}}]",
       "trial 0 with width = 6.8 (the high ends of their ranges)"},
      {"[{family: u_shape, trials: 3}]\nvary: {start: {x: 1000000}}", "no valid jitter"},
      {"[{family: u_shape, params: {depth: {values: [3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 0.01]}}, "
       "trials: 50}]",
       "scenario 'u_shape' trial 11"},
  };
  for (const Case& c : cases) {
    const std::string text = "scenarios: " + c.scenarios + "\n" + planners;
    const Suite s = Load(text);
    std::string error;
    EXPECT_FALSE(CheckSuite(s, &error)) << text;
    EXPECT_NE(error.find(c.fragment), std::string::npos) << "got: " << error << "\nwant: " << c.fragment;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(SuiteCheck, UpFrontWorkDoesNotGrowWithTheTrials) {
  // 100 000 trials of the CI suite: 8 trials of each scenario are built before the first
  // run; the 300 000 jobs per planner are computed, not listed.
  Suite s;
  std::string error;
  ASSERT_TRUE(LoadSuiteFile(kScenarios + "/ci.yaml", &s, &error)) << error;
  for (SuiteScenario& e : s.scenarios) e.trials = 100000;
  for (const SuiteScenario& e : s.scenarios) EXPECT_EQ(CheckedTrials(e), kCheckedTrials) << e.name;
  const JobList jobs(s);
  std::vector<std::string> labels;
  for (const SuitePlanner& p : s.planners) labels.push_back(p.label);
  std::sort(labels.begin(), labels.end());
  ASSERT_GE(labels.size(), 2u);
  ASSERT_EQ(jobs.size(), 300000u * labels.size());
  const std::string first = "runs/" + labels.front() + "/", second = "runs/" + labels[1] + "/";
  EXPECT_EQ(jobs[0].relative_path, first + "clutter/trial_0.json");
  EXPECT_EQ(jobs[99999].relative_path, first + "clutter/trial_99999.json");
  EXPECT_EQ(jobs[100000].relative_path, first + "l_corridor/trial_0.json");
  EXPECT_EQ(jobs[300000].relative_path, second + "clutter/trial_0.json");
  EXPECT_EQ(jobs[jobs.size() - 1].relative_path,
            "runs/" + labels.back() + "/u_shape/trial_99999.json");
  EXPECT_EQ(jobs[jobs.size() - 1].trial, 99999);
  // Fewer trials than the bound: all of them; a long values list: one per value.
  SuiteScenario few;
  few.trials = 3;
  EXPECT_EQ(CheckedTrials(few), 3);
  SuiteScenario sweep;
  sweep.trials = 100000;
  sweep.params["depth"].kind = ParamChoice::Kind::kValues;
  sweep.params["depth"].values.assign(30, 3.0);
  EXPECT_EQ(CheckedTrials(sweep), 30);
  // The loader caps values lists, so that bound holds too.
  std::string values = "[";
  for (std::size_t i = 0; i <= kMaxSweepValues; ++i) values += (i ? ", " : "") + std::string("3");
  EXPECT_FALSE(LoadSuiteString("scenarios: [{family: u_shape, params: {depth: {values: " + values +
                                   "]}}}]\nplanners: [dep]\n",
                               "t.yaml", kScenarios, &s, &error));
  EXPECT_NE(error.find("a sweep of 1001 values (allowed: at most 1000"), std::string::npos) << error;
}

class SuiteFolders : public depbench::test::FreshDirTest {
 protected:
  SuiteFolders() : FreshDirTest("depbench_suite_folders") {}
};

TEST_F(SuiteFolders, RunsAreNeverWrittenThroughALink) {
  const Suite s = Load("scenarios: [{family: u_shape, params: {time_limit: 1}}]\n"
                       "planners: [direct]\ntrials: 2\n");
  const fs::path out = dir_ / "out", outside = dir_ / "outside";
  fs::create_directories(out / "runs");
  fs::create_directories(outside);
  fs::create_directory_symlink(outside, out / "runs" / "direct");
  std::string error;
  EXPECT_FALSE(CheckNoSymlinks(out.string(), &error));
  EXPECT_EQ(error, (out / "runs" / "direct").string() +
                       ": is a symbolic link (output folders are written only through real "
                       "folders; remove it, or use --force or another --out)");
  SuiteRunOptions options;
  options.out_dir = out.string();
  options.resume = true;
  EXPECT_FALSE(RunSuite(s, options, nullptr, &error));
  EXPECT_NE(error.find("runs/direct: is a symbolic link"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_empty(outside));
  // A real folder is fine.
  fs::remove(out / "runs" / "direct");
  EXPECT_TRUE(CheckNoSymlinks(out.string(), &error)) << error;
  ASSERT_TRUE(RunSuite(s, options, nullptr, &error)) << error;
  EXPECT_TRUE(fs::is_regular_file(out / "runs" / "direct" / "u_shape" / "trial_1.json"));
}

TEST_F(SuiteFolders, TheFingerprintSaysWhatChanged) {
  const std::string text = "name: t\nseed: 4\ntrials: 3\nscenarios: [{family: u_shape}]\n"
                           "planners: [dep, {label: w0, planner: dep, params: {w_angle: 0}}]\n";
  const Suite base = Load(text);
  const std::string fp = SuiteFingerprint(base, "depbench 0.1.0 (build a)");
  std::string error;
  EXPECT_FALSE(CheckFingerprint(dir_.string(), fp, &error));
  EXPECT_NE(error.find("--resume: no fingerprint.json"), std::string::npos) << error;
  ASSERT_TRUE(WriteFingerprint(dir_.string(), fp, &error)) << error;
  EXPECT_TRUE(CheckFingerprint(dir_.string(), fp, &error)) << error;
  EXPECT_EQ(fp, SuiteFingerprint(Load(text), "depbench 0.1.0 (build a)"));  // canonical

  struct Case {
    std::string from, to, change;
  };
  const Case cases[] = {
      {"trials: 3", "trials: 4", "scenarios[0].trials: 3 -> 4"},
      {"seed: 4", "seed: 5", "seed: 4 -> 5"},
      {"w_angle: 0", "w_angle: 0.5", "planners[1].params.w_angle: 0.0 -> 0.5"},
      {"{family: u_shape}", "{family: u_shape, params: {width: 2.5}}",
       "scenarios[0].params.width: added"},
  };
  for (const Case& c : cases) {
    std::string changed = text;
    changed.replace(changed.find(c.from), c.from.size(), c.to);
    EXPECT_FALSE(CheckFingerprint(dir_.string(), SuiteFingerprint(Load(changed), "depbench 0.1.0 (build a)"),
                                  &error)) << c.to;
    EXPECT_NE(error.find("--resume with a different suite or binary than the one that started "
                         "the folder: " + c.change),
              std::string::npos) << error;
  }
  EXPECT_FALSE(CheckFingerprint(dir_.string(), SuiteFingerprint(base, "depbench 0.1.0 (build b)"),
                                &error));
  EXPECT_NE(error.find("binary: \"depbench 0.1.0 (build a)\" -> \"depbench 0.1.0 (build b)\""),
            std::string::npos) << error;
}

TEST_F(SuiteFolders, AnEditedScenarioFileIsADifferentSuite) {
  const fs::path scenario = dir_ / "s.yaml";
  std::ofstream(scenario) << "name: s\ngoal: {x: 3, y: 0}\n";
  const std::string text = "scenarios: [{file: " + scenario.string() + "}]\nplanners: [dep]\n";
  const std::string before = SuiteFingerprint(Load(text), "b");
  std::ofstream(scenario) << "name: s\ngoal: {x: 3, y: 0.5}\n";
  const std::string after = SuiteFingerprint(Load(text), "b");
  std::string error;
  ASSERT_TRUE(WriteFingerprint(dir_.string(), before, &error)) << error;
  EXPECT_FALSE(CheckFingerprint(dir_.string(), after, &error));
  EXPECT_NE(error.find("scenarios[0].scenario_hash: "), std::string::npos) << error;
  // The file's path depends on the folder the suite is run from; the fingerprint does not.
  const std::string by_name = "scenarios: [{file: s.yaml}]\nplanners: [dep]\n";
  Suite absolute, relative;
  ASSERT_TRUE(LoadSuiteString(by_name, "t.yaml", dir_.string(), &absolute, &error)) << error;
  ASSERT_TRUE(LoadSuiteString(by_name, "t.yaml", fs::relative(dir_).string(), &relative, &error))
      << error;
  EXPECT_NE(absolute.scenarios[0].file, relative.scenarios[0].file);
  EXPECT_EQ(SuiteFingerprint(absolute, "b"), SuiteFingerprint(relative, "b"));
}

}  // namespace
}  // namespace depbench::suites
