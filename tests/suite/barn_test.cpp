// The barn family: the automaton's rule and the passability check on hand-drawn grids, the
// layout of a built world, determinism, and the bundled 300-world suite.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "report/shortest_path.h"
#include "sim/scenario_io.h"
#include "suites/barn.h"
#include "suites/families.h"
#include "suites/runner.h"
#include "suites/suite_file.h"

namespace depbench::suites {
namespace {

// Rows listed top (last row) to bottom (row 0), 'X' filled, '.' empty.
BarnGrid Grid(const std::vector<std::string>& top_down) {
  BarnGrid g;
  g.rows = static_cast<int>(top_down.size());
  g.columns = static_cast<int>(top_down[0].size());
  g.filled.assign(std::size_t(g.rows) * g.columns, 0);
  for (int j = 0; j < g.rows; ++j) {
    const std::string& line = top_down[std::size_t(g.rows - 1 - j)];
    for (int i = 0; i < g.columns; ++i) g.filled[std::size_t(j) * g.columns + i] = line[i] == 'X';
  }
  return g;
}

TEST(BarnGrid, SmoothingRuleByHand) {
  const BarnGrid before = Grid({"X.....X",   // row 4
                                "X.....X",   // row 3
                                "X..X..X",   // row 2
                                "XXX...X",   // row 1
                                "XXX...X"});  // row 0
  const BarnGrid after = SmoothBarnGrid(before);
  // (3, 2) has one filled neighbour, (2, 1): emptied. (1, 2) has five, (0,1) (1,1) (2,1)
  // (0,2) (0,3): filled. (2, 2) has three, counted on the old grid with (3, 2) still filled:
  // kept empty. (2, 1) has four: kept. (2, 0) has three, the row below the grid counting empty:
  // kept. The side columns have 5 or more (beyond them counts filled): kept.
  const BarnGrid expected = Grid({"X.....X",
                                  "X.....X",
                                  "XX....X",
                                  "XXX...X",
                                  "XXX...X"});
  EXPECT_EQ(after.filled, expected.filled);
  // A steady state: one more step changes nothing ((1, 3) has 4 filled neighbours now).
  EXPECT_EQ(SmoothBarnGrid(after).filled, after.filled);
}

TEST(BarnGrid, CornersBeyondTheSideColumnsCountFilled) {
  // Side cell (0, 0): beyond the side column (-1, -1), (-1, 0), (-1, 1) count filled, the
  // first of them although it is also beyond the first row; with (0, 1) and (1, 1) that is 5:
  // filled (without the corner it would be 4 and stay empty). (2, 0): 3 beyond its side and
  // (1, 1): 4, kept empty. (1, 1): one filled neighbour, (0, 1): emptied. (0, 1): 3 beyond
  // the side (one beyond the last row) and (1, 1): 4, kept filled.
  const BarnGrid s = SmoothBarnGrid(Grid({"XX.",
                                          "..."}));
  EXPECT_EQ(s.filled, Grid({"X..",
                            "X.."}).filled);
}

TEST(BarnGrid, PassableNeedsTheRobotWindowAndFourNeighbours) {
  // 9 columns, a wall across columns 1-4 in row 2. With k = 1 a free cell needs its 3 x 3
  // window empty: in row 2 only column 6 (columns 5-7), so the robot passes there.
  BarnGrid g = Grid({"X.......X",
                     "X.......X",
                     "XXXXX...X",
                     "X.......X",
                     "X.......X"});
  EXPECT_TRUE(BarnGridPassable(g, 1));
  // Filling (6, 2) closes it for k = 1 (column 7's window holds the side wall), not for k = 0.
  g.filled[2 * 9 + 6] = 1;
  EXPECT_FALSE(BarnGridPassable(g, 1));
  EXPECT_TRUE(BarnGridPassable(g, 0));
  // A diagonal step is not a connection.
  EXPECT_FALSE(BarnGridPassable(Grid({"XX.XX",
                                      "X.XXX"}),
                                0));
}

TEST(BarnGrid, RobotCellsFromTheHalfWidth) {
  // Smallest k with (k + 1/2) cell >= half-width.
  EXPECT_EQ(BarnRobotCells(0.4, 0.24), 2);   // ours at scale 1.6: 2.5 x 0.24 = 0.60 >= 0.4
  EXPECT_EQ(BarnRobotCells(0.4, 0.15), 3);   // ours at BARN's cell: 2.5 x 0.15 = 0.375 < 0.4
  EXPECT_EQ(BarnRobotCells(0.215, 0.15), 1);  // a 0.43 m Jackal: 1.5 x 0.15 = 0.225
  EXPECT_EQ(BarnRobotCells(0.4, 0.8), 0);
}

TEST(Barn, LayoutAtTheDefaults) {
  sim::Scenario s;
  BarnGrid g;
  std::string error;
  ASSERT_TRUE(BuildBarn(BarnParams{}, 3, &s, &error, &g)) << error;
  EXPECT_EQ(s.name, "barn");
  // Cells 0.15 x 1.6 = 0.24 m; the grid's near edge 2 x 1.6 = 3.2 m ahead of the start, its
  // far edge 3.2 + 30 x 0.24 = 10.4 m, the goal 3.5 x 1.6 = 5.6 m beyond: 16 m; both face +y.
  EXPECT_EQ(s.start.x, 0.0);
  EXPECT_EQ(s.start.y, 0.0);
  EXPECT_DOUBLE_EQ(s.start.theta, 0.5 * std::numbers::pi);
  EXPECT_NEAR(s.goal.y, 16.0, 1e-12);
  // The start area: side walls on the side columns' centres (x = +-14.5 x 0.24 = +-3.48) from
  // the first row's centre (3.32) back to the wall 3 x 1.6 = 4.8 m behind the start.
  const auto& w = std::get<sim::Wall>(s.world.obstacles.at(0));
  ASSERT_EQ(w.points.size(), 4u);
  EXPECT_NEAR(w.points[0].x(), -3.48, 1e-12);
  EXPECT_NEAR(w.points[0].y(), 3.32, 1e-12);
  EXPECT_NEAR(w.points[1].y(), -4.8, 1e-12);
  EXPECT_NEAR(w.points[3].x(), 3.48, 1e-12);
  EXPECT_NEAR(w.thickness, 0.24, 1e-12);
  // One cylinder of diameter 0.24 per filled cell that has an empty neighbour or lies on the
  // grid's edge, on the cell lattice.
  int shown = 0;
  for (int j = 0; j < g.rows; ++j) {
    for (int i = 0; i < g.columns; ++i) {
      if (!g.Filled(i, j)) continue;
      bool hidden = true;
      for (int b = j - 1; b <= j + 1; ++b) {
        for (int a = i - 1; a <= i + 1; ++a) {
          hidden = hidden && a >= 0 && b >= 0 && a < g.columns && b < g.rows && g.Filled(a, b);
        }
      }
      shown += hidden ? 0 : 1;
    }
  }
  ASSERT_EQ(static_cast<int>(s.world.obstacles.size()), shown + 1);
  for (std::size_t k = 1; k < s.world.obstacles.size(); ++k) {
    const auto& c = std::get<sim::Circle>(s.world.obstacles[k]);
    EXPECT_NEAR(c.radius, 0.12, 1e-12);
    const double i = c.center.x() / 0.24 + 14.5, j = (c.center.y() - 3.2) / 0.24 - 0.5;
    EXPECT_NEAR(i, std::round(i), 1e-9);
    EXPECT_NEAR(j, std::round(j), 1e-9);
    EXPECT_TRUE(g.Filled(int(std::round(i)), int(std::round(j))));
  }
  // The side columns are filled in every row; the kept grid is passable; the world connects.
  for (int j = 0; j < g.rows; ++j) EXPECT_TRUE(g.Filled(0, j) && g.Filled(g.columns - 1, j));
  EXPECT_TRUE(BarnGridPassable(g, 2));
  EXPECT_TRUE(report::Connected(s, &error)) << error;
  EXPECT_TRUE(s.Validate(&error)) << error;
}

TEST(Barn, SquaresAndSeeds) {
  BarnParams p;
  p.squares = 1;
  sim::Scenario a, b, c;
  std::string error;
  ASSERT_TRUE(BuildBarn(p, 11, &a, &error)) << error;
  const auto& box = std::get<sim::Box>(a.world.obstacles.at(1));
  EXPECT_NEAR(box.size.x(), 0.24, 1e-12);
  EXPECT_NEAR(box.size.y(), 0.24, 1e-12);
  EXPECT_EQ(box.angle, 0.0);
  // Same seed, same bytes; another seed, another world.
  ASSERT_TRUE(BuildBarn(p, 11, &b, &error)) << error;
  ASSERT_TRUE(BuildBarn(p, 12, &c, &error)) << error;
  EXPECT_EQ(sim::WriteScenarioYaml(a), sim::WriteScenarioYaml(b));
  EXPECT_NE(sim::WriteScenarioYaml(a), sim::WriteScenarioYaml(c));
}

TEST(Barn, ImpossibleWorldsFailClearly) {
  BarnParams p;
  p.fill = 1.0;  // every inner cell filled, and smoothing keeps them
  p.max_attempts = 5;
  sim::Scenario s;
  std::string error;
  EXPECT_FALSE(BuildBarn(p, 1, &s, &error));
  EXPECT_NE(error.find("no valid world in max_attempts = 5"), std::string::npos) << error;
}

TEST(Barn, BadParametersNameTheKey) {
  sim::Scenario s;
  std::string error;
  EXPECT_FALSE(BuildFamily("barn", {{"columns", 6}}, 1, &s, &error));
  EXPECT_NE(error.find("barn.columns: 6 is out of range (7 to 200"), std::string::npos) << error;
  EXPECT_FALSE(BuildFamily("barn", {{"fill", 1.5}}, 1, &s, &error));
  EXPECT_NE(error.find("barn.fill: 1.5"), std::string::npos) << error;
  EXPECT_FALSE(BuildFamily("barn", {{"squares", 2}}, 1, &s, &error));
  EXPECT_NE(error.find("barn.squares"), std::string::npos) << error;
  EXPECT_FALSE(BuildFamily("barn", {{"smoothing", 2.5}}, 1, &s, &error));
  EXPECT_NE(error.find("not a whole number"), std::string::npos) << error;
  EXPECT_FALSE(BuildFamily("barn", {{"fil", 0.2}}, 1, &s, &error));
  EXPECT_NE(error.find("did you mean 'fill'"), std::string::npos) << error;
  // At scale 1.0 (0.15 m cells) our robot needs k = 3: 9 columns at least.
  EXPECT_FALSE(BuildFamily("barn", {{"scale", 1.0}, {"columns", 8}}, 1, &s, &error));
  EXPECT_NE(error.find("9 to 200"), std::string::npos) << error;
  // With the Jackal's turning disc (0.333 m) the window is k = 2 on 0.15 m cells: 7 columns.
  EXPECT_FALSE(BuildFamily("barn", {{"scale", 1.0}, {"robot_radius", 0.333}, {"columns", 6}}, 1,
                           &s, &error));
  EXPECT_NE(error.find("7 to 200"), std::string::npos) << error;
  EXPECT_FALSE(BuildFamily("barn", {{"robot_radius", 0.01}}, 1, &s, &error));
  EXPECT_NE(error.find("barn.robot_radius: 0.01 is out of range (0.05 to 5 m)"), std::string::npos)
      << error;
  EXPECT_TRUE(BuildFamily("barn", {{"fill", 0.25}, {"smoothing", 3}}, 1, &s, &error)) << error;
}

TEST(Barn, BarnScaleGivesBarnsCellAndWindow) {
  // BARN's grid: 0.15 m cells, cylinders of 0.075 m radius, a 5 x 5 robot window (k = 2).
  BarnParams p;
  p.scale = 1.0;
  p.robot_radius = 0.333;  // hypot(0.254, 0.215), the Jackal's turning disc
  EXPECT_DOUBLE_EQ(p.cell(), 0.15);
  EXPECT_EQ(BarnRobotCells(p.robot_radius, p.cell()), 2);  // 2.5 x 0.15 = 0.375 >= 0.333
  EXPECT_EQ(BarnRobotCells(0.225, 0.15), 1);                // the bound: 1.5 x 0.15 = 0.225
  EXPECT_EQ(BarnRobotCells(0.375, 0.15), 2);
  sim::Scenario s;
  BarnGrid g;
  std::string error;
  ASSERT_TRUE(BuildBarn(p, 3, &s, &error, &g)) << error;
  // BARN's layout in its own metres: grid from y = 2 to 2 + 30 x 0.15 = 6.5 m, goal 3.5 m
  // beyond at y = 10 m; side columns' centres at x = +-14.5 x 0.15 = +-2.175 m; back wall 3 m
  // behind the start.
  EXPECT_NEAR(s.goal.y, 10.0, 1e-12);
  const auto& w = std::get<sim::Wall>(s.world.obstacles.at(0));
  EXPECT_NEAR(w.points[0].x(), -2.175, 1e-12);
  EXPECT_NEAR(w.points[0].y(), 2.075, 1e-12);
  EXPECT_NEAR(w.points[1].y(), -3.0, 1e-12);
  EXPECT_NEAR(w.thickness, 0.15, 1e-12);
  EXPECT_NEAR(std::get<sim::Circle>(s.world.obstacles.at(1)).radius, 0.075, 1e-12);
  EXPECT_TRUE(BarnGridPassable(g, 2));
  // The connectivity check ran with a disc of robot_radius: the kept world connects for it.
  report::ShortestPathConfig disc;
  disc.inflation_radius = 0.333;
  report::ShortestPath path;
  ASSERT_TRUE(report::ComputeShortestPath(s, disc, &path, &error)) << error;
  EXPECT_TRUE(std::isfinite(path.length_m));
}

// The like-for-like suites: the 300-world design at BARN's scale with the Jackal, once with
// its LMS111 file and once with the UST-10LX of the BARN Challenge; the same worlds in both.
TEST(Barn, JackalSuitesAtBarnScale) {
  Suite lms, ust;
  std::string error;
  const std::string dir = std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/suites/";
  ASSERT_TRUE(LoadSuiteFile(dir + "barn_jackal.yaml", &lms, &error)) << error;
  ASSERT_TRUE(LoadSuiteFile(dir + "barn_jackal_ust10.yaml", &ust, &error)) << error;
  ASSERT_TRUE(CheckSuite(lms, &error)) << error;
  ASSERT_TRUE(CheckSuite(ust, &error)) << error;
  Suite barn;
  ASSERT_TRUE(LoadSuiteFile(dir + "barn.yaml", &barn, &error)) << error;
  for (const Suite* s : {&lms, &ust}) {
    ASSERT_EQ(s->scenarios.size(), 12u);
    ASSERT_EQ(s->robots.size(), 1u);
    EXPECT_EQ(s->robots[0].name, "jackal");
    EXPECT_EQ(s->seed, barn.seed);
    int worlds = 0;
    for (std::size_t i = 0; i < s->scenarios.size(); ++i) {
      const SuiteScenario& e = s->scenarios[i];
      EXPECT_EQ(e.name, barn.scenarios[i].name);
      EXPECT_EQ(e.params.at("fill").lo, barn.scenarios[i].params.at("fill").lo);
      EXPECT_EQ(e.params.at("smoothing").lo, barn.scenarios[i].params.at("smoothing").lo);
      EXPECT_EQ(e.params.at("scale").lo, 1.0) << e.name;
      EXPECT_EQ(e.params.at("robot_radius").lo, 0.333) << e.name;
      EXPECT_EQ(e.params.at("time_limit").lo, 100.0) << e.name;
      worlds += e.trials;
    }
    EXPECT_EQ(worlds, 300);
    // Every label of barn.yaml, once, on the Jackal.
    std::vector<std::string> labels;
    for (const SuitePlanner& p : s->planners) labels.push_back(p.label);
    std::vector<std::string> want;
    for (const SuitePlanner& p : barn.planners) want.push_back(p.label + ".jackal");
    EXPECT_EQ(labels, want);
    // One speed rule: the planners with their own top speed drive at the Jackal's 0.5 m/s.
    for (const SuitePlanner& p : s->planners) {
      if (p.planner == "dwa" || p.planner == "vph" || p.planner == "vph_noclip") {
        EXPECT_EQ(p.params.at("v_max"), planners::ParamValue(0.5)) << p.label;
      } else {
        EXPECT_TRUE(p.params.empty()) << p.label;
      }
    }
  }
  // Trial 0 and 24 of every entry: the Jackal's body and cruise, its scanner per suite, and
  // the same world in both suites.
  for (std::size_t i = 0; i < lms.scenarios.size(); ++i) {
    for (int trial : {0, 24}) {
      SuiteInstance a, b;
      ASSERT_TRUE(BuildInstance(lms, i, trial, &a, &error, 0)) << error;
      ASSERT_TRUE(BuildInstance(ust, i, trial, &b, &error, 0)) << error;
      EXPECT_EQ(a.scenario.robot.geometry.width, 0.43);
      EXPECT_NEAR(a.scenario.controller.v_com * a.scenario.robot.geometry.wheel_radius, 0.4998, 1e-12);
      EXPECT_NEAR(a.scenario.goal.y, 10.0, 1e-12);
      EXPECT_EQ(a.scenario.limits.time_limit, 100.0);
      EXPECT_EQ(a.scenario.lidar.beams, 541);
      EXPECT_EQ(a.scenario.lidar.range_min, 0.5);
      EXPECT_EQ(b.scenario.lidar.beams, 1081);
      EXPECT_EQ(b.scenario.lidar.rate_hz, 40.0);
      EXPECT_EQ(b.scenario.lidar.range_min, 0.06);
      EXPECT_EQ(b.scenario.lidar.range_max, 10.0);
      EXPECT_EQ(report::GeometryHash(a.scenario), report::GeometryHash(b.scenario));
      EXPECT_EQ(a.seed, b.seed);
    }
  }
  // The window check is the same in cells (k = 2 in both suites) and both connectivity discs
  // fit where the window does (0.4 / 0.24 = 1.67 and 0.333 / 0.15 = 2.22 cells, under the
  // window's 2.5), so every world is barn.yaml's grid at 1 / 1.6 the size: the same cylinders
  // on the same cells.
  int same = 0;
  for (std::size_t i = 0; i < lms.scenarios.size(); ++i) {
    for (int trial = 0; trial < lms.scenarios[i].trials; ++trial) {
      SuiteInstance a, b;
      ASSERT_TRUE(BuildInstance(lms, i, trial, &a, &error, 0)) << error;
      ASSERT_TRUE(BuildInstance(barn, i, trial, &b, &error)) << error;
      const auto& oa = a.scenario.world.obstacles;
      const auto& ob = b.scenario.world.obstacles;
      bool equal = oa.size() == ob.size();
      for (std::size_t k = 1; equal && k < oa.size(); ++k) {
        const auto& ca = std::get<sim::Circle>(oa[k]);
        const auto& cb = std::get<sim::Circle>(ob[k]);
        equal = std::abs(ca.center.x() * 1.6 - cb.center.x()) < 1e-9 &&
                std::abs(ca.center.y() * 1.6 - cb.center.y()) < 1e-9 &&
                std::abs(ca.radius * 1.6 - cb.radius) < 1e-12;
      }
      same += equal ? 1 : 0;
    }
  }
  EXPECT_EQ(same, 300);
}

// FNV-1a over the worlds' geometry hashes (report::GeometryHash: obstacles, bounds, start and
// goal, robot width), so a change in any world of the bundled suite shows, and nothing else does.
std::uint64_t Fnv(std::uint64_t value, std::uint64_t h) {
  for (int k = 0; k < 8; ++k) {
    h ^= (value >> (8 * k)) & 0xff;
    h *= 0x100000001b3ull;
  }
  return h;
}

TEST(Barn, BundledSuiteHasTheTwelveSettingsOfTheDataset) {
  Suite suite;
  std::string error;
  ASSERT_TRUE(LoadSuiteFile(std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/suites/barn.yaml",
                            &suite, &error))
      << error;
  ASSERT_EQ(suite.scenarios.size(), 12u);
  int worlds = 0;
  for (const SuiteScenario& e : suite.scenarios) {
    EXPECT_EQ(e.family, "barn");
    worlds += e.trials;
    // Fixed parameters only: a world depends on nothing but the seed, name and trial.
    for (const auto& [name, choice] : e.params) {
      EXPECT_EQ(choice.kind, ParamChoice::Kind::kFixed) << e.name << "." << name;
    }
    const double fill = e.params.at("fill").lo, smoothing = e.params.at("smoothing").lo;
    EXPECT_EQ(e.name, "barn_f" + std::to_string(int(std::lround(fill * 100))) + "_s" +
                          std::to_string(int(smoothing)));
  }
  EXPECT_EQ(worlds, 300);
  std::vector<std::string> labels;
  for (const SuitePlanner& p : suite.planners) labels.push_back(p.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"dep", "vph", "vph_noclip", "dwa", "vfh_plus", "ftg",
                                               "direct", "dep_guided", "vph_guided",
                                               "dwa_guided", "vfh_plus_guided", "ftg_guided",
                                               "direct_guided"}));
  // The guided labels switch the global guide on (docs/guide.md); the others keep the scenario's
  // guide.mode (none).
  for (const SuitePlanner& p : suite.planners) {
    const bool guided = p.label.size() > 7 && p.label.compare(p.label.size() - 7, 7, "_guided") == 0;
    EXPECT_EQ(p.guide.has_value(), guided) << p.label;
    if (guided) {
      EXPECT_EQ(*p.guide, planners::guide::GuideMode::kGrid) << p.label;
    }
  }
  // The 300 worlds hash to the value they had when the suite's results were
  // recorded in docs/results.md: the same worlds on every machine and in every build. A
  // deliberate change to the generator or to report::Connected changes it; then rerun the suite
  // and update both.
  // Every instance, in job order (entries by name, then trial).
  std::vector<std::size_t> order(suite.scenarios.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return suite.scenarios[a].name < suite.scenarios[b].name;
  });
  std::uint64_t h = 0xcbf29ce484222325ull;
  int built = 0;
  for (std::size_t index : order) {
    for (int trial = 0; trial < suite.scenarios[index].trials; ++trial) {
      SuiteInstance inst;
      ASSERT_TRUE(BuildInstance(suite, index, trial, &inst, &error)) << error;
      h = Fnv(report::GeometryHash(inst.scenario), h);
      ++built;
    }
  }
  ASSERT_EQ(built, 300);
  EXPECT_EQ(h, 0x21f255ed9f62b4bcull) << std::hex << h;
}

}  // namespace
}  // namespace depbench::suites
