// Scenario files: a full file, defaults, the round trip, --set, README coverage.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "report/scenario_json.h"
#include "sim/scenario_io.h"
#include "tests/scenario/load_helpers.h"

namespace depbench::sim {
namespace {

const std::string kSource = DEPBENCH_SOURCE_DIR;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A small valid file; tests add or change one key at a time.
const char* kMinimal =
    "name: t\n"
    "planner: direct\n"
    "goal: {x: 3, y: 1}\n";

using testing::LoadError;
using testing::LoadOk;

TEST(ScenarioLoad, FullFileHasEveryValue) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(LoadScenarioFile(kSource + "/tests/data/good/full.yaml", &s, &error)) << error;
  EXPECT_EQ(s.name, "full-example_1.0");
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_EQ(s.planner, "direct");
  EXPECT_EQ(s.source, kSource + "/tests/data/good/full.yaml");
  EXPECT_DOUBLE_EQ(s.world.obstacle_friction, 0.3);
  ASSERT_TRUE(s.world.bounds.has_value());
  EXPECT_EQ(s.world.bounds->first, Vec2(-5, -4));
  EXPECT_EQ(s.world.bounds->second, Vec2(15, 9));
  ASSERT_EQ(s.world.obstacles.size(), 4u);
  const auto& wall = std::get<Wall>(s.world.obstacles[0]);
  ASSERT_EQ(wall.points.size(), 3u);
  EXPECT_EQ(wall.points[2], Vec2(14, 8));
  EXPECT_DOUBLE_EQ(wall.thickness, 0.2);
  const auto& box = std::get<Box>(s.world.obstacles[1]);
  EXPECT_EQ(box.center, Vec2(5, 3));
  EXPECT_EQ(box.size, Vec2(1.0, 0.5));
  EXPECT_DOUBLE_EQ(box.angle, 0.25);
  const auto& circle = std::get<Circle>(s.world.obstacles[2]);
  EXPECT_EQ(circle.center, Vec2(8, -1));
  EXPECT_DOUBLE_EQ(circle.radius, 0.4);
  const auto& poly = std::get<Polygon>(s.world.obstacles[3]);
  ASSERT_EQ(poly.points.size(), 3u);
  EXPECT_EQ(poly.points[2], Vec2(10.5, 3));
  EXPECT_DOUBLE_EQ(s.start.x, 0.5);
  EXPECT_DOUBLE_EQ(s.start.y, -0.25);
  EXPECT_DOUBLE_EQ(s.start.theta, 0.1);
  EXPECT_DOUBLE_EQ(s.goal.x, 12);
  EXPECT_DOUBLE_EQ(s.goal.y, 6.5);
  EXPECT_DOUBLE_EQ(s.goal.theta, -1.5);
  const auto& g = s.robot.geometry;
  EXPECT_DOUBLE_EQ(g.width, 0.7);
  EXPECT_DOUBLE_EQ(g.front, 0.6);
  EXPECT_DOUBLE_EQ(g.rear, 0.1);
  EXPECT_DOUBLE_EQ(g.axle_track, 0.65);
  EXPECT_DOUBLE_EQ(g.wheel_radius, 0.1);
  EXPECT_DOUBLE_EQ(g.lidar_mount.x, 0.3);
  EXPECT_DOUBLE_EQ(g.lidar_mount.y, 0.01);
  EXPECT_DOUBLE_EQ(g.lidar_mount.theta, 0.02);
  ASSERT_EQ(s.robot.body_polygon.size(), 5u);
  EXPECT_EQ(s.robot.body_polygon[2], Vec2(0.7, 0));
  EXPECT_EQ(s.robot.drive, DriveModel::kIdeal);
  EXPECT_DOUBLE_EQ(s.robot.mass, 30);
  EXPECT_DOUBLE_EQ(s.robot.drive_load_fraction, 0.6);
  EXPECT_DOUBLE_EQ(s.robot.castor_front_x, 0.5);
  EXPECT_DOUBLE_EQ(s.robot.castor_rear_x, -0.05);
  EXPECT_DOUBLE_EQ(s.robot.wheel_friction, 0.9);
  EXPECT_DOUBLE_EQ(s.robot.castor_rolling_resistance, 0.03);
  EXPECT_DOUBLE_EQ(s.robot.wheel_max_speed, 5);
  EXPECT_DOUBLE_EQ(s.robot.wheel_max_accel, 9);
  EXPECT_DOUBLE_EQ(s.robot.wheel_max_force, 70);
  EXPECT_EQ(s.lidar.beams, 720);
  EXPECT_DOUBLE_EQ(s.lidar.rate_hz, 10);
  EXPECT_DOUBLE_EQ(s.lidar.range_min, 0.2);
  EXPECT_DOUBLE_EQ(s.lidar.range_max, 8);
  EXPECT_DOUBLE_EQ(s.lidar.noise_a, 0.001);
  EXPECT_DOUBLE_EQ(s.lidar.noise_b, 0.02);
  EXPECT_DOUBLE_EQ(s.lidar.dropout, 0.05);
  EXPECT_FALSE(s.lidar.rotating);
  EXPECT_EQ(s.odometry.ticks_per_rev, 2048);
  EXPECT_DOUBLE_EQ(s.odometry.tick_noise, 0.01);
  EXPECT_DOUBLE_EQ(s.odometry.rate_hz, 100);
  EXPECT_EQ(s.odometry.wheel_radius, 0.101);
  EXPECT_EQ(s.odometry.axle_track, 0.66);
  EXPECT_DOUBLE_EQ(s.controller.kp, 1.2);
  EXPECT_DOUBLE_EQ(s.controller.kd, 0.4);
  EXPECT_DOUBLE_EQ(s.controller.v_com, 1.4);
  EXPECT_DOUBLE_EQ(s.controller.goal_tolerance, 0.2);
  EXPECT_DOUBLE_EQ(s.controller.heading_tolerance, 0.1);
  EXPECT_DOUBLE_EQ(s.controller.rate_hz, 40);
  EXPECT_DOUBLE_EQ(s.physics.dt, 0.004);
  EXPECT_EQ(s.physics.velocity_iterations, 10);
  EXPECT_EQ(s.physics.position_iterations, 4);
  EXPECT_DOUBLE_EQ(s.limits.time_limit, 100);
  EXPECT_DOUBLE_EQ(s.limits.stuck_time, 15);
  EXPECT_DOUBLE_EQ(s.limits.stuck_distance, 0.2);
  EXPECT_FALSE(s.limits.stop_on_collision);
  EXPECT_FALSE(s.limits.orient_at_goal);
  ASSERT_EQ(s.planner_params.count("direct"), 1u);
  EXPECT_TRUE(s.planner_params.at("direct").empty());
}

TEST(ScenarioLoad, AbsentKeysKeepTheStructDefaults) {
  const Scenario s = LoadOk(kMinimal);
  const Scenario d;
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.seed, d.seed);
  EXPECT_TRUE(s.world.obstacles.empty());
  EXPECT_FALSE(s.world.bounds.has_value());
  EXPECT_DOUBLE_EQ(s.start.x, 0.0);
  EXPECT_DOUBLE_EQ(s.goal.x, 3.0);
  EXPECT_DOUBLE_EQ(s.goal.theta, 0.0);  // absent theta: 0
  EXPECT_EQ(s.lidar.beams, d.lidar.beams);
  EXPECT_DOUBLE_EQ(s.lidar.range_max, d.lidar.range_max);
  EXPECT_DOUBLE_EQ(s.physics.dt, d.physics.dt);
  EXPECT_DOUBLE_EQ(s.controller.kp, 1.1);  // the paper's gains
  EXPECT_DOUBLE_EQ(s.controller.kd, 0.5);
  EXPECT_DOUBLE_EQ(s.controller.v_com, 1.5);
  EXPECT_FALSE(s.odometry.wheel_radius.has_value());
  EXPECT_TRUE(s.robot.body_polygon.empty());
  EXPECT_EQ(s.robot.drive, DriveModel::kTraction);
  EXPECT_TRUE(s.planner_params.empty());
}

TEST(ScenarioLoad, BundledOpenFieldLoads) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(LoadScenarioFile(kSource + "/scenarios/open_field.yaml", &s, &error)) << error;
  EXPECT_EQ(s.name, "open_field");
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_EQ(std::get<Wall>(s.world.obstacles[0]).points.size(), 5u);
  // Bounds from the wall's extent: corners -2 and 8, 5 and -3, widened by half of 0.1 m.
  const auto b = WorldBounds(s);
  EXPECT_NEAR(b.first.x(), -2.05, 1e-12);
  EXPECT_NEAR(b.second.y(), 5.05, 1e-12);
  EXPECT_DOUBLE_EQ(s.goal.x, 6.0);
  EXPECT_DOUBLE_EQ(s.goal.y, 2.0);
}

TEST(ScenarioLoad, ErrorsAreOneLineWithPosition) {
  // Line 5 column 10 is where the value 0 of lidar.beams starts (after "  beams: ").
  const std::string e = LoadError(std::string(kMinimal) + "lidar:\n  beams: 0\n");
  EXPECT_EQ(e, "t.yaml:5:10: lidar.beams: must be an integer in [1, 10000], got 0");
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(ScenarioLoad, UnknownKeySuggestsTheNearest) {
  const std::string e = LoadError(std::string(kMinimal) + "lidar:\n  beems: 10\n");
  EXPECT_NE(e.find("t.yaml:5:3: lidar.beems: unknown key (did you mean 'beams'?"), std::string::npos)
      << e;
}

TEST(ScenarioLoad, ValidateMessagesGetTheKeysPosition) {
  // range_max below range_min is found by Validate(); the loader points at range_max.
  const std::string e =
      LoadError(std::string(kMinimal) + "lidar:\n  range_min: 2\n  range_max: 1\n");
  EXPECT_EQ(e.rfind("t.yaml:6:14: lidar.range_max: must be greater than lidar.range_min", 0), 0u)
      << e;
}

TEST(ScenarioLoad, PlannerBlockBooleansAndUnknownParameters) {
  // `direct` has no parameters, so any name is reported at its position.
  const std::string e = LoadError(std::string(kMinimal) + "planners:\n  direct: {speed: true}\n");
  EXPECT_NE(e.find("t.yaml:5:19: planners.direct.speed: unknown parameter 'speed'"),
            std::string::npos)
      << e;
  const std::string e2 = LoadError(std::string(kMinimal) + "planners:\n  direkt: {}\n");
  EXPECT_NE(e2.find("t.yaml:5:3: planners.direkt: unknown planner 'direkt' (did you mean "
                    "'direct'?"),
            std::string::npos)
      << e2;
}

bool SameObstacle(const Obstacle& a, const Obstacle& b) {
  if (a.index() != b.index()) return false;
  if (const auto* w = std::get_if<Wall>(&a)) {
    return w->points == std::get<Wall>(b).points && w->thickness == std::get<Wall>(b).thickness;
  }
  if (const auto* x = std::get_if<Box>(&a)) {
    const auto& y = std::get<Box>(b);
    return x->center == y.center && x->size == y.size && x->angle == y.angle;
  }
  if (const auto* c = std::get_if<Circle>(&a)) {
    return c->center == std::get<Circle>(b).center && c->radius == std::get<Circle>(b).radius;
  }
  return std::get<Polygon>(a).points == std::get<Polygon>(b).points;
}

void ExpectSame(const Scenario& a, const Scenario& b) {
  // Every scalar key, compared exactly (the writer must not round).
  const auto sa = ScenarioScalars(a);
  const auto sb = ScenarioScalars(b);
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].first, sb[i].first);
    EXPECT_TRUE(sa[i].second == sb[i].second) << sa[i].first;
  }
  EXPECT_EQ(a.world.bounds, b.world.bounds);
  ASSERT_EQ(a.world.obstacles.size(), b.world.obstacles.size());
  for (std::size_t i = 0; i < a.world.obstacles.size(); ++i) {
    EXPECT_TRUE(SameObstacle(a.world.obstacles[i], b.world.obstacles[i])) << i;
  }
  EXPECT_EQ(a.robot.body_polygon, b.robot.body_polygon);
  EXPECT_EQ(a.planner_params, b.planner_params);
}

TEST(ScenarioWrite, RoundTripIsExact) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(LoadScenarioFile(kSource + "/tests/data/good/full.yaml", &s, &error)) << error;
  // Values with no short decimal form must survive too.
  s.start.theta = 0.1 + 0.2;               // 0.30000000000000004
  s.lidar.noise_a = 1.0 / 3.0;
  s.physics.dt = 1.0 / 300.0;
  std::get<Box>(s.world.obstacles[1]).angle = -1e-300;
  const std::string yaml = WriteScenarioYaml(s);
  Scenario back;
  ASSERT_TRUE(LoadScenarioString(yaml, "written.yaml", &back, &error)) << error << "\n" << yaml;
  ExpectSame(s, back);
  // Writing again gives the same bytes.
  EXPECT_EQ(WriteScenarioYaml(back), yaml);
}

TEST(ScenarioWrite, DefaultsRoundTrip) {
  const Scenario s = LoadOk(kMinimal);
  Scenario back;
  std::string error;
  ASSERT_TRUE(LoadScenarioString(WriteScenarioYaml(s), "w.yaml", &back, &error)) << error;
  ExpectSame(s, back);
  EXPECT_FALSE(back.odometry.wheel_radius.has_value());
}

TEST(ScenarioSet, GoodSettings) {
  Scenario s = LoadOk(kMinimal);
  std::string error;
  ASSERT_TRUE(ApplySetting(&s, "lidar.beams", "180", &error)) << error;
  EXPECT_EQ(s.lidar.beams, 180);
  ASSERT_TRUE(ApplySetting(&s, "controller.kp", "1.0", &error)) << error;
  EXPECT_DOUBLE_EQ(s.controller.kp, 1.0);
  ASSERT_TRUE(ApplySetting(&s, "limits.time_limit", "60", &error)) << error;
  EXPECT_DOUBLE_EQ(s.limits.time_limit, 60);
  ASSERT_TRUE(ApplySetting(&s, "start.x", "1", &error)) << error;
  EXPECT_DOUBLE_EQ(s.start.x, 1.0);
  EXPECT_DOUBLE_EQ(s.start.y, 0.0);  // a map key merges: y untouched
  ASSERT_TRUE(ApplySetting(&s, "lidar.rotating", "false", &error)) << error;
  EXPECT_FALSE(s.lidar.rotating);
  ASSERT_TRUE(ApplySetting(&s, "robot.drive", "ideal", &error)) << error;
  EXPECT_EQ(s.robot.drive, DriveModel::kIdeal);
  EXPECT_EQ(s.lidar.caster, LidarCaster::kGrid);
  ASSERT_TRUE(ApplySetting(&s, "lidar.caster", "box2d", &error)) << error;
  EXPECT_EQ(s.lidar.caster, LidarCaster::kBox2d);
  ASSERT_TRUE(ApplySetting(&s, "odometry.wheel_radius", "0.149", &error)) << error;
  EXPECT_EQ(s.odometry.wheel_radius, 0.149);
  ASSERT_TRUE(ApplySetting(&s, "world.bounds", "{min: [-1, -2], max: [9, 8]}", &error)) << error;
  EXPECT_EQ(s.world.bounds->second, Vec2(9, 8));
  ASSERT_TRUE(ApplySetting(&s, "world.obstacles", "[{type: circle, center: [2, 2], radius: 0.3}]",
                           &error))
      << error;
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<Circle>(s.world.obstacles[0]).radius, 0.3);
  ASSERT_TRUE(ApplySetting(&s, "planners.direct", "{}", &error)) << error;
  EXPECT_EQ(s.planner_params.count("direct"), 1u);
  ASSERT_TRUE(ApplySetting(&s, "seed", "42", &error)) << error;
  EXPECT_EQ(s.seed, 42u);
  EXPECT_TRUE(s.Validate(&error)) << error;
}

TEST(ScenarioSet, BadSettingsLeaveTheScenarioUnchanged) {
  const Scenario before = LoadOk(kMinimal);
  struct Case {
    const char* key;
    const char* value;
    const char* expect;
  };
  const Case cases[] = {
      {"lidar.beams", "0", "--set lidar.beams: lidar.beams: must be an integer in [1, 10000], got 0"},
      {"lidar.beams", "1.5", "--set lidar.beams: lidar.beams: must be an integer in [1, 10000], got 1.5"},
      {"lidar.beams", "", "lidar.beams: must be an integer in [1, 10000], got nothing"},
      {"lidar.beems", "3", "--set lidar.beems: lidar.beems: unknown key (did you mean 'beams'?"},
      {"controller.kp", ".nan", "controller.kp: must be a number in [0.01, 100], got .nan (not finite)"},
      {"controller.kp", "1e999", "controller.kp: must be a number in [0.01, 100], got 1e999 (out of"},
      {"controller.kp", "\"1\"", "controller.kp: must be a number in [0.01, 100], got the string \"1\""},
      {"limits.time_limit", "-1", "limits.time_limit: must be a number in [0.1, 86400] s, got -1"},
      {"lidar.rotating", "yes", "lidar.rotating: must be true or false, got yes"},
      {"robot.drive", "magic", "robot.drive: must be traction or ideal, got magic"},
      {"lidar.caster", "bvh", "lidar.caster: must be grid or box2d, got bvh"},
      {"planner", "nope", "--set planner: planner: unknown planner 'nope'"},
      {"planners.direct.gain", "1", "planners.direct.gain: unknown parameter 'gain'"},
      {"direct.gain", "1", "--set direct.gain: planners.direct.gain: unknown parameter 'gain'"},
      {"start", "[1, 2]", "start: must be a map with keys x, y, theta, got a list"},
      {"start.x", "[1", "--set start.x: start.x: value: YAML syntax error"},
      {"lidar..beams", "1", "empty part in the key"},
  };
  for (const Case& c : cases) {
    Scenario s = before;
    std::string error;
    EXPECT_FALSE(ApplySetting(&s, c.key, c.value, &error)) << c.key << "=" << c.value;
    EXPECT_NE(error.find(c.expect), std::string::npos) << "got: " << error;
    EXPECT_EQ(WriteScenarioYaml(s), WriteScenarioYaml(before)) << c.key;
  }
}

TEST(ScenarioSet, ApplySettingsValidatesAfterTheLast) {
  Scenario s = LoadOk(kMinimal);
  std::string error;
  // range_min above the default range_max is fine once range_max follows.
  const std::vector<std::string> ok = {"lidar.range_min=13", "lidar.range_max=20"};
  ASSERT_TRUE(ApplySettings(&s, ok, &error)) << error;
  EXPECT_DOUBLE_EQ(s.lidar.range_min, 13);
  const std::vector<std::string> bad = {"lidar.range_max=5"};
  EXPECT_FALSE(ApplySettings(&s, bad, &error));
  EXPECT_EQ(error.rfind("--set lidar.range_max: lidar.range_max: must be greater than", 0), 0u)
      << error;
  EXPECT_DOUBLE_EQ(s.lidar.range_max, 20);  // unchanged on failure
  const std::vector<std::string> no_eq = {"lidar.beams"};
  EXPECT_FALSE(ApplySettings(&s, no_eq, &error));
  EXPECT_NE(error.find("must be key=value"), std::string::npos) << error;
}

TEST(ScenarioDocs, ReadmeListsEveryKey) {
  const std::string readme = ReadAll(kSource + "/scenarios/README.md");
  const std::string tables = ScenarioKeysMarkdown();
  if (readme.find(tables) == std::string::npos) {
    const std::string path = ::testing::TempDir() + "scenario_keys.md";
    std::ofstream(path) << tables;
    ADD_FAILURE() << "scenarios/README.md does not hold the generated key tables; paste "
                  << path << " into it";
  }
  for (const ScenarioKeyInfo& k : ScenarioKeys()) {
    EXPECT_NE(readme.find("`" + k.path + "`"), std::string::npos) << k.path;
  }
  // Structured keys are documented by hand.
  for (const char* k : {"world.bounds", "world.obstacles", "robot.body_polygon", "planners",
                        "type: wall", "type: box", "type: circle", "type: polygon"}) {
    EXPECT_NE(readme.find(k), std::string::npos) << k;
  }
}

TEST(ScenarioJson, HoldsEffectiveValues) {
  const Scenario s =
      LoadOk(std::string(kMinimal) +
             "world:\n  obstacles:\n"
             "    - {type: wall, points: [[-1, -1], [5, -1], [5, 3]], thickness: 0.2}\n");
  const nlohmann::json j = report::ScenarioToJson(s);
  EXPECT_EQ(j["name"], "t");
  EXPECT_EQ(j["lidar"]["beams"], 360);
  EXPECT_EQ(j["robot"]["drive"], "traction");
  EXPECT_EQ(j["robot"]["lidar_mount"]["x"], 0.35);
  EXPECT_EQ(j["odometry"]["wheel_radius"], 0.15);  // absent: the true radius
  EXPECT_EQ(j["world"]["obstacles"][0]["type"], "wall");
  EXPECT_EQ(j["world"]["obstacles"][0]["points"][2][1], 3.0);
  // Bounds from the wall: its corners widened by half the 0.2 m thickness.
  EXPECT_NEAR(j["world"]["bounds"]["min"][0].get<double>(), -1.1, 1e-12);
  EXPECT_NEAR(j["world"]["bounds"]["max"][1].get<double>(), 3.1, 1e-12);
  // Default rectangle: rear -0.15, half width 0.4.
  EXPECT_EQ(j["robot"]["body_polygon"][0][0], -0.15);
  EXPECT_EQ(j["robot"]["body_polygon"][0][1], -0.4);
  EXPECT_TRUE(j["planners"].is_object());
  EXPECT_FALSE(j.contains("source"));
}

const char* kMovers =
    "world:\n"
    "  bounds: {min: [-5, -5], max: [10, 5]}\n"
    "  movers:\n"
    "    - {name: cart, shape: box, size: [0.6, 1.0], angle: 0.2, motion: velocity,\n"
    "       start: [5, -3], velocity: [0, 0.6], region: {min: [-5, -4.5], max: [10, 4.5]}, phase: 1.5}\n"
    "    - {shape: circle, radius: 0.25, motion: social_force, path: [[8, 1], [-2, 1]], mode: once,\n"
    "       social: {relaxation_time: 0.4, view_angle: 3}}\n"
    "    - {shape: polygon, points: [[0, 0], [0.5, 0], [0.2, 0.4]], motion: waypoints,\n"
    "       path: [[2, 2], [6, 2], [6, -2]], speeds: [0.5, 0.7, 0.9], mode: loop}\n";

TEST(ScenarioLoad, MoversWithTheirKeysAndDefaults) {
  const Scenario s = LoadOk(std::string(kMinimal) + kMovers);
  ASSERT_EQ(s.world.movers.size(), 3u);
  const MovingObstacle& cart = s.world.movers[0];
  EXPECT_EQ(cart.name, "cart");
  EXPECT_EQ(cart.shape.kind, MoverShape::Kind::kBox);
  EXPECT_EQ(cart.shape.size, Vec2(0.6, 1.0));
  EXPECT_DOUBLE_EQ(cart.shape.angle, 0.2);
  EXPECT_EQ(cart.motion, MoverMotion::kVelocity);
  EXPECT_EQ(cart.velocity, Vec2(0, 0.6));
  ASSERT_TRUE(cart.region.has_value());
  EXPECT_EQ(cart.region->second, Vec2(10, 4.5));
  EXPECT_DOUBLE_EQ(cart.phase, 1.5);
  const MovingObstacle& walker = s.world.movers[1];
  EXPECT_EQ(walker.motion, MoverMotion::kSocialForce);
  ASSERT_EQ(walker.speeds.size(), 1u);
  EXPECT_DOUBLE_EQ(walker.speeds[0], 1.34);  // Helbing and Molnar's mean desired speed
  EXPECT_EQ(walker.mode, PathMode::kOnce);
  EXPECT_DOUBLE_EQ(walker.social.relaxation_time, 0.4);
  EXPECT_DOUBLE_EQ(walker.social.view_angle, 3.0);
  EXPECT_DOUBLE_EQ(walker.social.mover_strength, 2.1);  // the rest at H&M's values
  EXPECT_DOUBLE_EQ(walker.social.obstacle_range, 0.2);
  const MovingObstacle& shuttle = s.world.movers[2];
  EXPECT_EQ(shuttle.shape.points.size(), 3u);
  EXPECT_EQ(shuttle.speeds, (std::vector<double>{0.5, 0.7, 0.9}));
  EXPECT_EQ(shuttle.mode, PathMode::kLoop);
  EXPECT_DOUBLE_EQ(shuttle.phase, 0.0);
  EXPECT_EQ(MoverLabel(shuttle, 2), "mover2");
}

TEST(ScenarioLoad, MoversRoundTripThroughTheWriter) {
  const Scenario s = LoadOk(std::string(kMinimal) + kMovers);
  const std::string yaml = WriteScenarioYaml(s);
  EXPECT_NE(yaml.find("  movers:\n    - {name: \"cart\", shape: box"), std::string::npos) << yaml;
  const Scenario back = LoadOk(yaml);
  EXPECT_EQ(WriteScenarioYaml(back), yaml);
  // Without movers the writer writes no movers key, as before movers existed.
  EXPECT_EQ(WriteScenarioYaml(LoadOk(kMinimal)).find("movers"), std::string::npos);
  // --set replaces the list.
  Scenario edited = s;
  std::string error;
  ASSERT_TRUE(ApplySetting(&edited, "world.movers", "[]", &error)) << error;
  EXPECT_TRUE(edited.world.movers.empty());
  EXPECT_FALSE(ApplySetting(&edited, "world.movers",
                            "[{shape: circle, radius: 0.3, motion: waypoints, path: [[3, 3], [4, 3]], speed: 0}]",
                            &error));
  EXPECT_NE(error.find("world.movers[0].speed: must be a number in (0, 100] m/s, got 0"),
            std::string::npos) << error;
}

TEST(ScenarioDocs, ReadmeHoldsTheMoverTable) {
  const std::string readme = ReadAll(kSource + "/scenarios/README.md");
  const std::string table = MoverKeysMarkdown();
  if (readme.find(table) == std::string::npos) {
    const std::string path = ::testing::TempDir() + "mover_keys.md";
    std::ofstream(path) << table;
    ADD_FAILURE() << "scenarios/README.md does not hold the generated mover table; paste "
                  << path << " into it";
  }
  EXPECT_NE(readme.find("world.movers"), std::string::npos);
}

}  // namespace
}  // namespace depbench::sim
