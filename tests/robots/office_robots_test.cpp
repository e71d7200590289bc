// Issue 15's "done when": the office floor of a map_server map (scenarios/office_map.yaml)
// runs with every planner and every bundled robot, through the bundled suite
// scenarios/suites/robots.yaml (trial 0 of each label), and no run ends in "error".
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <tuple>

#include "planners/registry.h"
#include "sim/runner.h"
#include "suites/runner.h"
#include "suites/suite_file.h"

namespace depbench::suites {
namespace {

namespace fs = std::filesystem;

const std::string kSource = DEPBENCH_SOURCE_DIR;

const Suite& RobotsSuite() {
  static const Suite suite = [] {
    Suite s;
    std::string error;
    if (!LoadSuiteFile(kSource + "/scenarios/suites/robots.yaml", &s, &error)) {
      ADD_FAILURE() << error;
    }
    return s;
  }();
  return suite;
}

std::vector<std::string> PlannerNames() {
  std::vector<std::string> out;
  for (const planners::PlannerInfo& p : planners::AllPlanners()) out.emplace_back(p.name);
  return out;
}

TEST(OfficeRobots, TheSuiteListsEveryPlannerAndEveryBundledRobot) {
  const Suite& s = RobotsSuite();
  std::set<std::string> robots, bundled;
  for (const SuiteRobot& r : s.robots) robots.insert(r.name);
  for (const auto& e : fs::directory_iterator(kSource + "/robots")) {
    if (e.path().extension() == ".yaml") bundled.insert(e.path().stem().string());
  }
  EXPECT_EQ(robots, bundled);
  EXPECT_EQ(bundled.size(), 3u);  // paper, jackal, turtlebot3_burger
  std::set<std::string> labels, expected;
  for (const SuitePlanner& p : s.planners) labels.insert(p.label);
  for (const std::string& planner : PlannerNames()) {
    for (const std::string& robot : bundled) expected.insert(planner + "." + robot);
  }
  EXPECT_EQ(labels, expected);
  ASSERT_EQ(s.scenarios.size(), 1u);
  EXPECT_EQ(s.scenarios[0].name, "office_map");
  std::string error;
  EXPECT_TRUE(CheckSuite(s, &error)) << error;
}

class OfficeRun : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(OfficeRun, EndsWithoutError) {
  const auto& [planner, robot] = GetParam();
  const Suite& s = RobotsSuite();
  const std::string label = planner + "." + robot;
  const SuitePlanner* p = nullptr;
  for (const SuitePlanner& q : s.planners) {
    if (q.label == label) p = &q;
  }
  ASSERT_NE(p, nullptr) << label;
  SuiteInstance inst;
  std::string error;
  ASSERT_TRUE(BuildInstance(s, 0, 0, &inst, &error, p->robot)) << error;
  EXPECT_EQ(inst.scenario.robot.geometry.width,
            robot == "jackal" ? 0.43 : robot == "turtlebot3_burger" ? 0.178 : 0.8);
  const sim::RunRecord rec = sim::RunEpisode(inst.scenario, p->planner, p->params, inst.seed);
  EXPECT_NE(rec.outcome, sim::Outcome::kError) << label << ": " << rec.message;
}

INSTANTIATE_TEST_SUITE_P(
    EveryPlannerAndRobot, OfficeRun,
    ::testing::Combine(::testing::ValuesIn(PlannerNames()),
                       ::testing::Values("paper", "jackal", "turtlebot3_burger")),
    [](const auto& param_info) {
      return std::get<0>(param_info.param) + "_" + std::get<1>(param_info.param);
    });

}  // namespace
}  // namespace depbench::suites
