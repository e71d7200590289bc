// Compact obstacle lists (`type: circles`, `type: boxes`): one obstacle per centre, the
// messages about the built world at the centre's position, the written file one by one.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "sim/scenario_io.h"
#include "tests/scenario/load_helpers.h"

namespace depbench::sim {
namespace {

using testing::LoadError;
using testing::LoadOk;

std::string World(const std::string& obstacles) {
  if (obstacles.empty()) return "name: c\nworld:\n  bounds: {min: [-1, -5], max: [10, 6]}\nstart: {x: 0, y: 0}\ngoal: {x: 9, y: 0}\n";
  return "name: c\nworld:\n  bounds: {min: [-1, -5], max: [10, 6]}\n  obstacles:\n" + obstacles +
         "start: {x: 0, y: 0}\ngoal: {x: 9, y: 0}\n";
}

TEST(CompactObstacles, CirclesAndBoxesExpandInOrder) {
  const Scenario s = LoadOk(World(
      "    - {type: circle, center: [5, 5], radius: 0.2}\n"
      "    - {type: circles, radius: 0.3, centers: [[3, 2], [4, -2], [6, 2]]}\n"
      "    - {type: boxes, size: [0.4, 0.2], angle: 0.5, centers: [[7, 3], [8, -3]]}\n"));
  ASSERT_EQ(s.world.obstacles.size(), 6u);
  const Circle& c = std::get<Circle>(s.world.obstacles[2]);
  EXPECT_EQ(c.center, Vec2(4, -2));
  EXPECT_EQ(c.radius, 0.3);
  const Box& b = std::get<Box>(s.world.obstacles[5]);
  EXPECT_EQ(b.center, Vec2(8, -3));
  EXPECT_EQ(b.size, Vec2(0.4, 0.2));
  EXPECT_EQ(b.angle, 0.5);
  // The written file lists them one by one and reads back to the same file.
  const std::string yaml = WriteScenarioYaml(s);
  EXPECT_NE(yaml.find("{type: circle, center: [6, 2], radius: 0.3}"), std::string::npos) << yaml;
  Scenario back;
  std::string error;
  ASSERT_TRUE(LoadScenarioString(yaml, "w.yaml", &back, &error)) << error;
  EXPECT_EQ(WriteScenarioYaml(back), yaml);
}

TEST(CompactObstacles, MessagesPointAtTheCentre) {
  // The second centre of the circles overlaps the robot at the origin: obstacle 2 of the
  // built world, at the second centre's line and column.
  EXPECT_EQ(LoadError(World("    - {type: circle, center: [5, 5], radius: 0.2}\n"
                            "    - {type: circles, radius: 0.3,\n"
                            "       centers: [[3, 2],\n"
                            "                 [0.5, 0]]}\n")),
            "t.yaml:8:18: world.obstacles[2]: overlaps the robot at the start pose (allowed: at "
            "least 0.005 m clearance)");
  // A plain obstacle after a compact entry keeps its own keys' positions.
  EXPECT_EQ(LoadError(World("    - {type: circles, radius: 0.3, centers: [[3, 2], [4, 2]]}\n"
                            "    - {type: box, center: [5, 5], size: [0.001, 1]}\n")),
            "t.yaml:6:42: world.obstacles[2].size[0]: must be in [0.01, 2000] m, got 0.001");
  EXPECT_EQ(LoadError(World("    - {type: circles, centers: [[3, 2]]}\n")),
            "t.yaml:5:7: world.obstacles[0].radius: missing (circles need it)");
  EXPECT_EQ(LoadError(World("    - {type: boxes, size: [1, 1], centers: []}\n")),
            "t.yaml:5:44: world.obstacles[0].centers: must list at least one centre [x, y]");
  EXPECT_NE(LoadError(World("    - {type: boxes, size: [1, 1], radius: 1, centers: [[3, 3]]}\n"))
                .find("t.yaml:5:35: world.obstacles[0].radius: unknown key"),
            std::string::npos);
}

// `plot.view` (the picture's zoom) reads, writes back and is checked.
TEST(PlotView, ReadsWritesAndIsChecked) {
  const Scenario s = LoadOk(World("") + "plot:\n  view: {min: [1, -2], max: [4, 2.5]}\n");
  ASSERT_TRUE(s.view.has_value());
  EXPECT_EQ(s.view->first, Vec2(1, -2));
  EXPECT_EQ(s.view->second, Vec2(4, 2.5));
  const std::string yaml = WriteScenarioYaml(s);
  EXPECT_NE(yaml.find("plot:\n  view: {min: [1, -2], max: [4, 2.5]}\n"), std::string::npos) << yaml;
  Scenario back;
  std::string error;
  ASSERT_TRUE(LoadScenarioString(yaml, "w.yaml", &back, &error)) << error;
  EXPECT_EQ(WriteScenarioYaml(back), yaml);
  EXPECT_EQ(LoadError(World("") + "plot:\n  view: {min: [4, 0], max: [1, 1]}\n"),
            "t.yaml:7:9: plot.view: min must be below max in x and in y, got min [4, 0], max [1, 1]");
  EXPECT_NE(LoadError(World("") + "plot:\n  veiw: {min: [4, 0], max: [1, 1]}\n")
                .find("t.yaml:7:3: plot.veiw: unknown key (known here: view)"),
            std::string::npos);
}

}  // namespace
}  // namespace depbench::sim
