// Robot files (robots/README.md): the bundled files, precedence of the scenario's keys over
// the file's, paths, one-line errors at the right file:line:column, and suites that list robots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <string>

#include "sim/runner.h"
#include "sim/scenario_io.h"
#include "suites/runner.h"
#include "suites/suite_file.h"
#include "tests/common/test_dir.h"

namespace depbench::sim {
namespace {

namespace fs = std::filesystem;

const std::string kSource = DEPBENCH_SOURCE_DIR;
const std::string kRobots = kSource + "/robots/";

// A robot on an empty floor: any robot of up to 2 m fits.
const char* kFloor =
    "name: floor\n"
    "planner: direct\n"
    "goal: {x: 3, y: 1}\n";

class RobotFile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::FreshTestDir("robot_file"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

  std::string LoadError(const std::string& path) {
    Scenario s;
    std::string error;
    EXPECT_FALSE(LoadScenarioFile(path, &s, &error)) << path;
    return error;
  }

  Scenario Load(const std::string& path) {
    Scenario s;
    std::string error;
    EXPECT_TRUE(LoadScenarioFile(path, &s, &error)) << error;
    return s;
  }

  fs::path dir_;
};

Scenario WithRobot(const std::string& file) {
  Scenario s;
  std::string error;
  EXPECT_TRUE(LoadScenarioString(kFloor, "floor.yaml", &s, &error)) << error;
  const std::vector<std::string> set = {"robot.file=" + kRobots + file};
  EXPECT_TRUE(ApplySettings(&s, set, &error)) << error;
  return s;
}

TEST(BundledRobots, PaperIsExactlyTheDefaults) {
  Scenario plain;
  std::string error;
  ASSERT_TRUE(LoadScenarioString(kFloor, "floor.yaml", &plain, &error)) << error;
  EXPECT_EQ(WriteScenarioYaml(WithRobot("paper.yaml")), WriteScenarioYaml(plain));
}

TEST(BundledRobots, PaperGivesTheSameTrajectoryHash) {
  const std::string path = kSource + "/scenarios/single_obstacle.yaml";
  Scenario plain, paper;
  std::string error;
  ASSERT_TRUE(LoadScenarioFile(path, &plain, &error)) << error;
  ASSERT_TRUE(LoadScenarioFile(path, &paper, &error)) << error;
  const std::vector<std::string> set = {"robot.file=../robots/paper.yaml"};  // as world.map
  ASSERT_TRUE(ApplySettings(&paper, set, &error)) << error;
  const RunRecord a = RunEpisode(plain, "dep", {}, 1);
  const RunRecord b = RunEpisode(paper, "dep", {}, 1);
  EXPECT_EQ(a.outcome, Outcome::kSuccess);
  EXPECT_NE(a.trajectory_hash, 0u);
  EXPECT_EQ(a.trajectory_hash, b.trajectory_hash);
}

TEST(BundledRobots, JackalHasItsDataSheetFigures) {
  const Scenario s = WithRobot("jackal.yaml");
  EXPECT_DOUBLE_EQ(s.robot.geometry.width, 0.43);
  EXPECT_DOUBLE_EQ(s.robot.geometry.front + s.robot.geometry.rear, 0.508);
  EXPECT_DOUBLE_EQ(s.robot.mass, 17.0);
  // 2.0 m/s top speed at 0.098 m wheels, to 1 mm/s.
  EXPECT_NEAR(s.robot.wheel_max_speed * s.robot.geometry.wheel_radius, 2.0, 1e-3);
  EXPECT_DOUBLE_EQ(s.robot.drive_load_fraction, 1.0);
  // LMS111: 270 degrees at 0.5 degrees, 0.5 to 20 m.
  EXPECT_EQ(s.lidar.beams, 541);
  ASSERT_TRUE(s.lidar.angle_min && s.lidar.angle_max);
  EXPECT_NEAR(*s.lidar.angle_max - *s.lidar.angle_min, 1.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR((*s.lidar.angle_max - *s.lidar.angle_min) / (s.lidar.beams - 1), std::numbers::pi / 360.0,
              1e-12);
  EXPECT_DOUBLE_EQ(s.lidar.range_min, 0.5);
  EXPECT_DOUBLE_EQ(s.lidar.range_max, 20.0);
  EXPECT_DOUBLE_EQ(s.controller.v_com, 5.1);
  std::string error;
  EXPECT_TRUE(s.Validate(&error)) << error;
}

TEST(BundledRobots, TurtleBot3BurgerHasItsEmanualFigures) {
  const Scenario s = WithRobot("turtlebot3_burger.yaml");
  EXPECT_DOUBLE_EQ(s.robot.geometry.width, 0.178);
  EXPECT_DOUBLE_EQ(s.robot.geometry.front, 0.037);  // below the old 0.1 m lower bound
  EXPECT_NEAR(s.robot.geometry.front + s.robot.geometry.rear, 0.138, 1e-15);
  EXPECT_DOUBLE_EQ(s.robot.mass, 1.0);
  EXPECT_NEAR(s.robot.wheel_max_speed * s.robot.geometry.wheel_radius, 0.22, 1e-12);
  EXPECT_DOUBLE_EQ(s.robot.castor_front_x, -0.081);  // one ball castor
  EXPECT_DOUBLE_EQ(s.robot.castor_rear_x, -0.081);
  EXPECT_EQ(s.lidar.beams, 360);
  EXPECT_FALSE(s.lidar.angle_min.has_value());  // the full circle
  EXPECT_DOUBLE_EQ(s.lidar.rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(s.lidar.range_min, 0.12);
  EXPECT_DOUBLE_EQ(s.lidar.range_max, 3.5);
  EXPECT_EQ(s.odometry.ticks_per_rev, 4096);
  EXPECT_LE(s.controller.v_com, s.robot.wheel_max_speed);
  std::string error;
  EXPECT_TRUE(s.Validate(&error)) << error;
}

TEST(BundledRobots, ABodyShorterThanBox2dsSizesIsRefused) {
  // robot.front may be below 0.1 m now (the Burger's 0.037 m), but not the body's length.
  Scenario s = WithRobot("paper.yaml");
  std::string error;
  const std::vector<std::string> set = {"robot.rear=0", "robot.front=0.09"};
  EXPECT_FALSE(ApplySettings(&s, set, &error));
  EXPECT_EQ(error, "--set robot.front: robot.front: the body length front + rear must be at "
                   "least 0.1 m (as robot.width, the sizes Box2D is tuned for in a moving "
                   "body), got 0.09");
}

TEST_F(RobotFile, KeysBesideFileAndTheScenariosLidarKeysWinWhateverTheirOrder) {
  Write("robots/r.yaml", "robot:\n  width: 0.5\n  mass: 9\nlidar:\n  beams: 100\n  rate_hz: 7\n");
  // lidar comes before robot in the file: the robot file is still read first.
  const Scenario s = Load(Write("s.yaml", std::string(kFloor) +
                                              "lidar: {beams: 90}\n"
                                              "robot: {mass: 3, file: robots/r.yaml}\n"));
  EXPECT_DOUBLE_EQ(s.robot.geometry.width, 0.5);  // the file's
  EXPECT_DOUBLE_EQ(s.robot.mass, 3.0);            // beside file
  EXPECT_EQ(s.lidar.beams, 90);                   // the scenario's lidar key
  EXPECT_DOUBLE_EQ(s.lidar.rate_hz, 7.0);         // the file's
  EXPECT_DOUBLE_EQ(s.robot.geometry.front, 0.65); // in neither: the default
}

TEST_F(RobotFile, PathsAreRelativeToTheScenariosFolder) {
  Write("robots/r.yaml", "robot:\n  width: 0.6\n");
  const Scenario s =
      Load(Write("sub/s.yaml", std::string(kFloor) + "robot: {file: ../robots/r.yaml}\n"));
  EXPECT_DOUBLE_EQ(s.robot.geometry.width, 0.6);
}

TEST_F(RobotFile, SetReplacesTheWholeRobotButNotTheCaster) {
  Write("robots/r.yaml", "robot:\n  width: 0.6\n");
  Scenario s = Load(Write("s.yaml", std::string(kFloor) +
                                        "robot: {mass: 30}\nlidar: {beams: 90, caster: box2d}\n"));
  std::string error;
  const std::vector<std::string> set = {"robot.file=robots/r.yaml", "robot.mass=5"};
  ASSERT_TRUE(ApplySettings(&s, set, &error)) << error;
  EXPECT_DOUBLE_EQ(s.robot.geometry.width, 0.6);
  EXPECT_DOUBLE_EQ(s.robot.mass, 5.0);      // the later --set
  EXPECT_EQ(s.lidar.beams, 360);            // back to the default: the file is the whole robot
  EXPECT_EQ(s.lidar.caster, LidarCaster::kBox2d);  // how rays are cast: the scenario's
}

TEST_F(RobotFile, TheWrittenScenarioHoldsTheResolvedValuesAndNoFile) {
  Write("robots/r.yaml", "robot:\n  width: 0.6\nlidar:\n  beams: 180\n");
  const Scenario s = Load(Write("s.yaml", std::string(kFloor) + "robot: {file: robots/r.yaml}\n"));
  const std::string yaml = WriteScenarioYaml(s);
  EXPECT_EQ(yaml.find("file:"), std::string::npos);
  EXPECT_NE(yaml.find("  width: 0.6\n"), std::string::npos);
  fs::remove(dir_ / "robots" / "r.yaml");  // self-contained: loads without the robot file
  Scenario again;
  std::string error;
  ASSERT_TRUE(LoadScenarioString(yaml, "again.yaml", &again, &error)) << error;
  EXPECT_EQ(WriteScenarioYaml(again), yaml);
}

TEST_F(RobotFile, EachProblemIsOneLineAtItsFileLineAndColumn) {
  const std::string r = (dir_ / "robots" / "r.yaml").string();
  const std::string s = (dir_ / "s.yaml").string();
  const std::string uses = std::string(kFloor) + "robot: {file: robots/r.yaml}\n";
  struct Case {
    std::string robot_file;
    std::string scenario;
    std::string expected_start;
  };
  const std::vector<Case> cases = {
      {"robot:\n  widthh: 0.5\n", uses,
       r + ":2:3: robot.widthh: unknown key (did you mean 'width'? known here: width, front,"},
      {"lidar:\n  beams: 0\n", uses,
       r + ":2:10: lidar.beams: must be an integer in [1, 10000], got 0"},
      {"limits:\n  time_limit: 5\n", uses,
       r + ":1:1: limits: not a robot or sensor key (a robot file holds robot, lidar, "
           "controller, odometry; set it in the scenario)"},
      {"lidar:\n  caster: grid\n", uses,
       r + ":2:3: lidar.caster: not a property of the robot (a robot file holds lidar keys"},
      {"controller:\n  kp: 2\n", uses,
       r + ":2:3: controller.kp: not a property of the robot (a robot file holds controller "
           "keys v_com; set it in the scenario)"},
      {"robot:\n  file: other.yaml\n", uses,
       r + ":2:3: robot.file: a robot file cannot name another one"},
      {"robot: [1, 2]\n", uses, r + ":1:8: robot: must be a map with keys width, front,"},
      {"robot:\n  width: 0.5\n  width: 0.6\n", uses, r + ":3:3: robot.width: "},
      // Cross-key rules found by Validate point at the robot file's value...
      {"robot:\n  castor_front_x: 0.9\n", uses,
       r + ":2:19: robot.castor_front_x: must be in [-0.15, 0.65] m (on the centre line inside "
           "the body), got 0.9"},
      // ... unless the scenario set the key: then at the scenario's.
      {"robot:\n  castor_front_x: 0.9\n",
       std::string(kFloor) + "robot: {file: robots/r.yaml,\n  castor_front_x: 0.95}\n",
       s + ":5:19: robot.castor_front_x: must be in [-0.15, 0.65] m"},
      {"robot:\n  width: 0.5\n", std::string(kFloor) + "robot: {file: robots/r.yaml, widthh: 1}\n",
       s + ":4:30: robot.widthh: unknown key (did you mean 'width'?"},
      {"robot:\n  width: 0.5\n", std::string(kFloor) + "robot: {file: robots/none.yaml}\n",
       s + ":4:15: robot.file: no such robot file '" + (dir_ / "robots" / "none.yaml").string() +
           "'"},
      {"robot:\n  width: 0.5\n", std::string(kFloor) + "robot: {file: [a]}\n",
       s + ":4:15: robot.file: must be the path of a robot file"},
      {"robot: {width: 0.5\n", uses, r + ":"},  // a YAML syntax error, in the robot file
  };
  for (const Case& c : cases) {
    Write("robots/r.yaml", c.robot_file);
    const std::string error = LoadError(Write("s.yaml", c.scenario));
    EXPECT_EQ(error.rfind(c.expected_start, 0), 0u) << c.robot_file << "\n -> " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace depbench::sim

namespace depbench::suites {
namespace {

namespace fs = std::filesystem;

const std::string kSource = DEPBENCH_SOURCE_DIR;

const char* kTwoRobots =
    "name: two\n"
    "trials: 3\n"
    "scenarios:\n"
    "  - family: u_shape\n"
    "planners: [dep, {label: straight, planner: direct}]\n"
    "robots:\n"
    "  - ../../robots/paper.yaml\n"
    "  - {file: ../../robots/turtlebot3_burger.yaml, name: tb3}\n";

Suite LoadSuite(const std::string& text) {
  Suite s;
  std::string error;
  EXPECT_TRUE(LoadSuiteString(text, "two.yaml", kSource + "/scenarios/suites", &s, &error))
      << error;
  return s;
}

TEST(SuiteRobots, EveryLabelRunsOncePerRobot) {
  const Suite s = LoadSuite(kTwoRobots);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].name, "paper");  // the file's stem
  EXPECT_EQ(s.robots[1].name, "tb3");
  std::vector<std::string> labels;
  for (const SuitePlanner& p : s.planners) labels.push_back(p.label + ":" + std::to_string(p.robot));
  EXPECT_EQ(labels, (std::vector<std::string>{"dep.paper:0", "dep.tb3:1", "straight.paper:0",
                                              "straight.tb3:1"}));
  const JobList jobs(s);
  EXPECT_EQ(jobs.size(), 4u * 3u);  // 2 planners x 2 robots x 1 scenario x 3 trials
  EXPECT_EQ(jobs[4].label, "dep.tb3");
  std::string error;
  EXPECT_TRUE(CheckSuite(s, &error)) << error;
}

TEST(SuiteRobots, EachRobotMeetsTheSameDrawsWithItsOwnBody) {
  const Suite s = LoadSuite(kTwoRobots);
  for (int trial = 0; trial < 3; ++trial) {
    SuiteInstance paper, tb3;
    std::string error;
    ASSERT_TRUE(BuildInstance(s, 0, trial, &paper, &error, 0)) << error;
    ASSERT_TRUE(BuildInstance(s, 0, trial, &tb3, &error, 1)) << error;
    EXPECT_EQ(paper.seed, tb3.seed);
    EXPECT_EQ(paper.scenario.world.obstacles.size(), tb3.scenario.world.obstacles.size());
    EXPECT_DOUBLE_EQ(paper.scenario.robot.geometry.width, 0.8);
    EXPECT_DOUBLE_EQ(tb3.scenario.robot.geometry.width, 0.178);
    EXPECT_EQ(tb3.scenario.lidar.range_max, 3.5);
  }
}

TEST(SuiteRobots, ASuiteNamedByARelativePathFindsItsRobots) {
  // The robot's path is resolved once, against the suite's folder, not again against the
  // scenario's.
  const std::string rel =
      fs::relative(kSource + "/scenarios/suites/robots.yaml", fs::current_path()).string();
  ASSERT_FALSE(fs::path(rel).is_absolute());
  Suite s;
  std::string error;
  ASSERT_TRUE(LoadSuiteFile(rel, &s, &error)) << error;
  ASSERT_EQ(s.robots.size(), 3u);
  EXPECT_TRUE(fs::path(s.robots[1].file).is_absolute()) << s.robots[1].file;
  SuiteInstance inst;
  ASSERT_TRUE(BuildInstance(s, 0, 0, &inst, &error, 1)) << error;
  EXPECT_DOUBLE_EQ(inst.scenario.robot.geometry.width, 0.43);  // jackal
}

TEST(SuiteRobots, TheFingerprintNamesEachRobot) {
  const Suite s = LoadSuite(kTwoRobots);
  const std::string f = SuiteFingerprint(s, "test");
  EXPECT_NE(f.find("\"robot\": \"tb3\""), std::string::npos) << f;
  EXPECT_NE(f.find("\"robot_hash\""), std::string::npos) << f;
}

TEST(SuiteRobots, BadRobotEntriesAreOneLine) {
  const std::string head =
      "name: two\nscenarios:\n  - family: u_shape\nplanners: [dep]\nrobots:\n";
  struct Case {
    std::string robots;
    std::string expected_start;
  };
  const std::vector<Case> cases = {
      {"  - ../../robots/none.yaml\n", "two.yaml:6:5: robots[0]: no such robot file"},
      {"  - {file: ../../robots/paper.yaml, nmae: x}\n", "two.yaml:6:"},
      {"  - ../../robots/paper.yaml\n  - {file: ../../robots/jackal.yaml, name: paper}\n",
       "two.yaml:7:5: robots[1].name: robot name 'paper' used twice"},
      {"  - {file: ../../robots/paper.yaml, name: a/b}\n", "two.yaml:6:"},
      {"  - ../office_map.yaml\n", "two.yaml:6:5: robots[0]: bad robot file: " + kSource +
                                       "/scenarios/office_map.yaml:"},
  };
  for (const Case& c : cases) {
    Suite s;
    std::string error;
    EXPECT_FALSE(LoadSuiteString(head + c.robots, "two.yaml", kSource + "/scenarios/suites", &s,
                                 &error))
        << c.robots;
    EXPECT_EQ(error.rfind(c.expected_start, 0), 0u) << c.robots << "\n -> " << error;
  }
}

}  // namespace
}  // namespace depbench::suites
