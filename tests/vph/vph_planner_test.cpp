// The VPH planner end to end on synthetic scans: modes, frames, parameters, bad input, Reset.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "planners/registry.h"
#include "planners/vph/vph.h"
#include "tests/common/test_rng.h"
#include "tests/vph/vph_test_util.h"

namespace depbench::planners {
namespace {

using namespace vph_test;  // the scans, the rig and the constants of these tests

struct Call {
  Scan scan = UniformScan(360);
  Pose2 pose;
  Pose2 goal{5.0, 0.0, 0.0};
  RobotGeometry robot;  // 0.8 m wide: R = 0.4 * 1.25 = 0.5 m; LiDAR 0.35 m ahead of the axle
  double time_s = 0.0;
  Twist2 velocity;
  DriveLimits limits;

  PlannerOutput Run(vph_test::VphRig& p) const {
    return p.Plan(PlannerInput{scan, pose, goal, robot, time_s, velocity, limits});
  }
};

std::unique_ptr<VphRig> Vph() { return std::make_unique<VphRig>(); }
double D(const ParamMap& p, const char* name) { return std::get<double>(p.at(name)); }

bool Finite(const PlannerOutput& out) {
  return std::isfinite(out.target.x()) && std::isfinite(out.target.y()) &&
         !std::isnan(out.speed_cap_mps) && out.speed_cap_mps >= 0.0;
}

// A wall ahead: beams 350..10 at 0.9 m. D = 0.9 - 0.5 = 0.4 over 350 - 33 .. 10 + 33
// (asin(0.5 / 0.9) = 33.75 deg -> 33 beams), so beams 317..43 are blocked and the one
// valley is 44..316. Its edges see 12 m: clip asin((0.5 + 1.0) / 12) = 7.18 deg -> 8 beams
// a side, leaving 52..308. The robot is at (1, 2) facing +y; the goal is 10 m ahead, 1 m right
// (robot frame (10, -1) -> odometry (2, 12)); from the LiDAR it is at (9.65, -1), bearing
// -5.92 deg, behind the wall (free 0.4 m < 9.70 m), so no goal mode.
Call WallAhead() {
  Call c;
  SetBeams(&c.scan, 350, 10, 0.9);
  c.pose = Pose2{1.0, 2.0, kPi / 2.0};
  c.goal = Pose2{2.0, 12.0, 0.0};
  return c;
}

TEST(VphPlanner, RegisteredWithAndWithoutClipping) {
  std::string error;
  ASSERT_NE(CreatePlanner("vph", {}, &error), nullptr) << error;
  ASSERT_NE(CreatePlanner("vph_noclip", {}, &error), nullptr) << error;
  EXPECT_TRUE(std::get<bool>(VphRig("vph").Parameters().at("clip")));
  EXPECT_FALSE(std::get<bool>(VphRig("vph_noclip").Parameters().at("clip")));
}

TEST(VphPlanner, DefaultsAreTheDocumentedOnes) {
  const ParamMap p = Vph()->Parameters();
  EXPECT_EQ(p.size(), 18u);
  EXPECT_EQ(D(p, "r_safety_factor"), 1.25);
  EXPECT_EQ(D(p, "d_f"), 1.0);
  EXPECT_EQ(D(p, "d_f_speed_gain"), 0.0);
  EXPECT_NEAR(D(p, "w_max"), 10.0 * kDeg, 1e-15);
  EXPECT_EQ(D(p, "clip_angle"), 0.0);
  EXPECT_EQ(D(p, "k1"), 1.0);
  EXPECT_EQ(D(p, "k2"), 1.2);
  EXPECT_EQ(D(p, "v_max"), 0.225);
  EXPECT_EQ(D(p, "a_brake"), 0.05);
  EXPECT_EQ(D(p, "lookahead"), 1.0);
  EXPECT_NEAR(D(p, "rotate_in_place_angle"), kPi / 2.0, 1e-15);
  EXPECT_EQ(D(p, "align_angle"), 0.2);
  EXPECT_TRUE(std::get<bool>(p.at("turn_on_spot")));
  EXPECT_EQ(std::get<std::string>(p.at("field_of_view")), "circle");
  EXPECT_TRUE(std::get<bool>(p.at("clip_keep_centre")));
  EXPECT_TRUE(std::get<bool>(p.at("goal_in_reach")));
  EXPECT_EQ(std::get<std::string>(p.at("speed_law")), "brake");
  std::string error;
  EXPECT_TRUE(VphConfig{}.Validate(&error)) << error;
}

TEST(VphPlanner, ValleyModeClipsAndPicksTheGoalSide) {
  auto p = Vph();
  const PlannerOutput out = WallAhead().Run(*p);
  const vph_test::VphView d = p->diagnostics();
  EXPECT_EQ(d.mode, "valley");
  ASSERT_EQ(d.histogram.size(), 360u);
  EXPECT_NEAR(d.histogram[0], 0.4, 1e-12);
  EXPECT_NEAR(d.histogram[43], 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(d.histogram[44], 11.5);
  ASSERT_EQ(d.valleys.size(), 1u);
  EXPECT_EQ(d.valleys[0], std::make_pair(44, 316));
  ASSERT_EQ(d.valleys_clipped.size(), 1u);
  EXPECT_EQ(d.valleys_clipped[0], std::make_pair(52, 308));
  // Cost (deg): 308 = -52: 52 + 1.2 * 46.08 = 107.3; 52: 52 + 1.2 * 57.92 = 121.5. -> -52 deg.
  EXPECT_NEAR(d.chosen_direction, -52.0 * kDeg, 1e-12);
  EXPECT_EQ(out.motion, Motion::kTrack);
  EXPECT_FALSE(out.target_is_goal);
  // Target 1.0 m (min(11.5, lookahead)) from the axle at -52 deg: robot frame
  // (0.6157, -0.7880); rotated by +90 deg and moved to (1, 2): (1.7880, 2.6157).
  EXPECT_NEAR(out.target.x(), 1.0 + std::sin(52.0 * kDeg), 1e-12);
  EXPECT_NEAR(out.target.y(), 2.0 + std::cos(52.0 * kDeg), 1e-12);
  // Speed: D = min(D_sel 11.5, D ahead 0.4) = 0.4 -> sqrt(2 * 0.05 * 0.4) = 0.2 m/s.
  EXPECT_NEAR(out.speed_cap_mps, 0.2, 1e-12);
}

TEST(VphPlanner, NoClipKeepsTheDirectionsNearTheEdge) {
  auto p = std::make_unique<VphRig>("vph_noclip");
  WallAhead().Run(*p);
  const vph_test::VphView d = p->diagnostics();
  ASSERT_EQ(d.valleys_clipped.size(), 1u);
  EXPECT_EQ(d.valleys_clipped[0], std::make_pair(44, 316));
  EXPECT_NEAR(d.chosen_direction, -44.0 * kDeg, 1e-12);  // the valley's right edge
  // clip = 0 through Configure is the same planner.
  auto q = Vph();
  std::string error;
  ASSERT_TRUE(q->Configure({{"clip", false}}, &error)) << error;
  WallAhead().Run(*q);
  EXPECT_EQ(q->diagnostics().chosen_direction, d.chosen_direction);
}

TEST(VphPlanner, FixedClipAngle) {
  auto p = Vph();
  std::string error;
  ASSERT_TRUE(p->Configure({{"clip_angle", 5.0 * kDeg}}, &error)) << error;
  WallAhead().Run(*p);
  // 5 deg -> 5 beams a side: 44 + 5 = 49, 316 - 5 = 311 (= -49 deg, the goal side).
  EXPECT_EQ(p->diagnostics().valleys_clipped[0], std::make_pair(49, 311));
  EXPECT_NEAR(p->diagnostics().chosen_direction, -49.0 * kDeg, 1e-12);
}

TEST(VphPlanner, GoalModeWhenNothingLiesBeforeTheGoal) {
  auto p = Vph();
  Call c;  // open scan; goal (5, 0): 4.65 m from the LiDAR, free 11.5 m along it
  const PlannerOutput out = c.Run(*p);
  EXPECT_EQ(p->diagnostics().mode, "goal");
  EXPECT_TRUE(out.target_is_goal);
  EXPECT_EQ(out.target, Vec2(5.0, 0.0));
  // sqrt(2 * 0.05 * 11.5) = 1.07 > 0.225: capped at v_max.
  EXPECT_DOUBLE_EQ(out.speed_cap_mps, 0.225);
  EXPECT_EQ(p->diagnostics().valleys, (std::vector<std::pair<int, int>>{{0, 359}}));
}

// All beams at 1.0 m except 60..120 at 1.4 m. 1.0 m beams block +/- 30 with D = 0.5; 1.4 m
// beams block +/- 20 (asin(0.5 / 1.4) = 20.92 deg) with D = 0.9. Beam 90 is 31 beams from the
// nearest 1.0 m beams (59, 121), so only it keeps D = 0.9: the freest, but < D_f = 1.0.
TEST(VphPlanner, NoFreeDirectionTurnsInPlaceTowardTheFreestSide) {
  auto p = Vph();
  Call c;
  c.scan = UniformScan(360, 1.0);
  SetBeams(&c.scan, 60, 120, 1.4);
  const PlannerOutput out = c.Run(*p);
  const vph_test::VphView d = p->diagnostics();
  EXPECT_EQ(d.mode, "turn-freest");
  EXPECT_NEAR(d.histogram[90], 0.9, 1e-12);
  EXPECT_NEAR(d.histogram[89], 0.5, 1e-12);
  EXPECT_NEAR(d.histogram[91], 0.5, 1e-12);
  EXPECT_TRUE(d.valleys.empty());
  EXPECT_EQ(out.motion, Motion::kRotateInPlace);
  EXPECT_EQ(out.speed_cap_mps, 0.0);
  EXPECT_NEAR(d.chosen_direction, kPi / 2.0, 1e-12);
  EXPECT_NEAR(out.target.x(), 0.0, 1e-12);  // 1.0 m from the axle at +90 deg
  EXPECT_NEAR(out.target.y(), 1.0, 1e-12);
}

TEST(VphPlanner, LidarYawIsTurnedIntoTheRobotFrame) {
  auto p = Vph();
  Call c;
  c.robot.lidar_mount.theta = kPi / 2.0;  // beam 0 looks left; beam 270 looks ahead
  c.goal = Pose2{20.0, 0.0, 0.0};        // 19.65 m > 11.5 m free: not goal mode
  const PlannerOutput out = c.Run(*p);
  EXPECT_EQ(p->diagnostics().mode, "valley");
  EXPECT_NEAR(p->diagnostics().chosen_direction, 0.0, 1e-12);
  EXPECT_NEAR(out.target.x(), 1.0, 1e-12);
  EXPECT_NEAR(out.target.y(), 0.0, 1e-12);
}

TEST(VphPlanner, ConfigureRejectsBadParametersAndChangesNothing) {
  auto p = Vph();
  const ParamMap before = p->Parameters();
  std::string error;
  EXPECT_FALSE(p->Configure({{"d_ff", 1.0}}, &error));
  EXPECT_NE(error.find("unknown parameter 'd_ff'"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean 'd_f'"), std::string::npos) << error;
  // One good and one bad value: neither is applied.
  EXPECT_FALSE(p->Configure({{"k1", 2.0}, {"d_f", -1.0}}, &error));
  EXPECT_EQ(error, "d_f: must be a number in [0, 12] m, got -1");
  const std::vector<std::pair<std::string, double>> bad = {
      {"lookahead", 0.05},   {"r_safety_factor", 0.9},
      {"a_brake", kNaN},      {"w_max", 7.0},        {"clip_angle", 2.0},
      {"v_max", 0.0},         {"d_f_speed_gain", -1.0}, {"k2", kInf},
      {"rotate_in_place_angle", 4.0}, {"align_angle", 1.6}};
  for (const auto& [name, value] : bad) {
    error.clear();
    EXPECT_FALSE(p->Configure({{name, value}}, &error)) << name;
    EXPECT_EQ(error.rfind(name + ": must be ", 0), 0u) << error;
  }
  EXPECT_FALSE(p->Configure({{"clip", 1.0}}, &error));  // a bool: true or false only
  EXPECT_EQ(error, "clip: must be true or false, got 1");
  EXPECT_FALSE(p->Configure({{"k1", 0.0}, {"k2", 0.0}}, &error));
  EXPECT_EQ(p->Parameters(), before);
  ASSERT_TRUE(p->Configure({{"k1", 2.0}, {"d_f", 1.0}}, &error)) << error;
  EXPECT_EQ(D(p->Parameters(), "k1"), 2.0);
  EXPECT_EQ(D(p->Parameters(), "d_f"), 1.0);
}

// d_f_speed_gain = 8 s. All beams at 2.5 m: D = 2.0 everywhere. Cycle 1 (t = 0, at rest):
// D_f = 1.0, all free. Cycle 2 (t = 1 s, 0.25 m further): v = 0.25 m/s, D_f = 1.0 + 8 * 0.25
// = 3.0 > 2.0, nothing free. After Reset the speed history is gone: cycle 2 alone is free.
TEST(VphPlanner, SpeedDependentSafetyDistanceAndResetDeterminism) {
  auto p = Vph();
  std::string error;
  ASSERT_TRUE(p->Configure({{"d_f_speed_gain", 8.0}}, &error)) << error;
  Call c1;
  c1.scan = UniformScan(360, 2.5);
  c1.goal = Pose2{20.0, 0.0, 0.0};
  Call c2 = c1;
  c2.pose = Pose2{0.25, 0.0, 0.0};
  c2.time_s = 1.0;

  const PlannerOutput a1 = c1.Run(*p);
  EXPECT_EQ(p->diagnostics().mode, "valley");
  const PlannerOutput a2 = c2.Run(*p);
  EXPECT_EQ(p->diagnostics().mode, "turn-freest");
  const std::vector<double> hist2 = p->diagnostics().histogram;

  p->Reset();
  c2.Run(*p);
  EXPECT_EQ(p->diagnostics().mode, "valley");

  p->Reset();
  const PlannerOutput b1 = c1.Run(*p);
  const PlannerOutput b2 = c2.Run(*p);
  EXPECT_EQ(a1.target, b1.target);
  EXPECT_EQ(a1.speed_cap_mps, b1.speed_cap_mps);
  EXPECT_EQ(a2.target, b2.target);
  EXPECT_EQ(a2.motion, b2.motion);
  EXPECT_EQ(a2.speed_cap_mps, b2.speed_cap_mps);
  EXPECT_EQ(p->diagnostics().histogram, hist2);
}

TEST(VphPlanner, DegenerateInputsGiveFiniteOutput) {
  auto p = Vph();
  {  // empty scan: nothing known to be free -> stop
    Call c;
    c.scan = Scan{};
    const PlannerOutput out = c.Run(*p);
    EXPECT_TRUE(Finite(out));
    EXPECT_EQ(out.motion, Motion::kStop);
    EXPECT_EQ(p->diagnostics().mode, "no-scan");
  }
  {  // every beam no-return: free at range_max -> the goal 4.65 m away is in reach
    Call c;
    c.scan = UniformScan(360, kNoReturn);
    const PlannerOutput out = c.Run(*p);
    EXPECT_TRUE(Finite(out));
    EXPECT_TRUE(out.target_is_goal);
  }
  {  // every beam NaN: treated like no-return
    Call c;
    c.scan = UniformScan(360, kNaN);
    const PlannerOutput out = c.Run(*p);
    EXPECT_TRUE(Finite(out));
    EXPECT_TRUE(out.target_is_goal);
    for (double h : p->diagnostics().histogram) EXPECT_DOUBLE_EQ(h, 11.5);
  }
  {  // every beam at range_min 0.15: D = -0.35 everywhere -> turn, no speed
    Call c;
    c.scan = UniformScan(360, 0.15);
    const PlannerOutput out = c.Run(*p);
    EXPECT_TRUE(Finite(out));
    EXPECT_EQ(out.motion, Motion::kRotateInPlace);
    EXPECT_EQ(out.speed_cap_mps, 0.0);
  }
  {  // goal at the robot's position: 0.35 m behind the LiDAR, free -> the goal itself
    Call c;
    c.goal = c.pose;
    const PlannerOutput out = c.Run(*p);
    EXPECT_TRUE(Finite(out));
    EXPECT_TRUE(out.target_is_goal);
    EXPECT_EQ(out.target, Vec2(0.0, 0.0));
  }
  {  // goal exactly at the LiDAR: bearing undefined, taken as 0
    Call c;
    c.goal = Pose2{0.35, 0.0, 0.0};
    EXPECT_TRUE(Finite(c.Run(*p)));
  }
  {  // non-finite pose, goal, geometry or range_max
    Call c;
    c.pose.x = kNaN;
    PlannerOutput out = c.Run(*p);
    EXPECT_TRUE(Finite(out));
    EXPECT_EQ(out.motion, Motion::kStop);
    EXPECT_EQ(p->diagnostics().mode, "bad-input");
    c = Call{};
    c.goal.y = kInf;
    out = c.Run(*p);
    EXPECT_TRUE(Finite(out));
    EXPECT_EQ(out.motion, Motion::kStop);
    c = Call{};
    c.robot.width = kNaN;
    EXPECT_TRUE(Finite(c.Run(*p)));
    c = Call{};
    c.scan.range_max = kInf;
    EXPECT_TRUE(Finite(c.Run(*p)));
  }
  {  // tiny scans
    for (int n : {1, 2, 3, 5}) {
      Call c;
      c.scan = UniformScan(n, 1.0);
      EXPECT_TRUE(Finite(c.Run(*p))) << n << " beams";
    }
  }
}

// Targets far off the heading are first turned to on the spot (DEP's rule): open scan, goal
// 20 m away (beyond the 11.5 m free: valley mode, the chosen direction is the goal bearing).
TEST(VphPlanner, TurnsOnTheSpotTowardTargetsBehindWithHysteresis) {
  auto p = Vph();
  Call c;
  c.robot.lidar_mount.x = 0.0;  // LiDAR on the axle: goal bearings are the same from both
  auto bearing_goal = [&](double deg) {
    c.goal = Pose2{20.0 * std::cos(deg * kDeg), 20.0 * std::sin(deg * kDeg), 0.0};
    return c.Run(*p);
  };
  EXPECT_EQ(bearing_goal(100.0).motion, Motion::kRotateInPlace);  // 100 deg > 90 deg
  EXPECT_NEAR(p->diagnostics().chosen_direction, 100.0 * kDeg, 1e-12);
  EXPECT_EQ(bearing_goal(30.0).motion, Motion::kRotateInPlace);  // turning: 30 deg > 0.2 rad
  EXPECT_EQ(bearing_goal(10.0).motion, Motion::kTrack);          // 10 deg < 0.2 rad (11.5 deg)
  EXPECT_EQ(bearing_goal(30.0).motion, Motion::kTrack);          // not turning: 30 < 90 deg
  bearing_goal(100.0);
  p->Reset();  // forgets that it was turning
  EXPECT_EQ(bearing_goal(30.0).motion, Motion::kTrack);
}

TEST(VphPlanner, RandomGarbageScansGiveFiniteOutput) {
  testing::TestRng rng(20240611);
  const double specials[] = {kNoReturn, kNaN, kInf, -kInf, -1.0, 1e300, 1e-300, 0.15, 12.0};
  auto p = Vph();
  for (int cycle = 0; cycle < 300; ++cycle) {
    Call c;
    const int n = 1 + static_cast<int>(rng.Uniform() * 720.0);
    c.scan = UniformScan(n);
    for (double& r : c.scan.ranges) {
      const double u = rng.Uniform();
      r = u < 0.3 ? specials[static_cast<int>(rng.Uniform() * 9.0)] : rng.Uniform(0.0, 15.0);
    }
    c.pose = Pose2{rng.Uniform(-5.0, 5.0), rng.Uniform(-5.0, 5.0), rng.Uniform(-4.0, 4.0)};
    c.goal = Pose2{rng.Uniform(-5.0, 5.0), rng.Uniform(-5.0, 5.0), 0.0};
    c.time_s = 0.02 * cycle;
    const PlannerOutput out = c.Run(*p);
    ASSERT_TRUE(Finite(out)) << "cycle " << cycle;
    ASSERT_TRUE(std::isfinite(p->diagnostics().chosen_direction));
    for (double h : p->diagnostics().histogram) ASSERT_TRUE(std::isfinite(h));
  }
}

}  // namespace
}  // namespace depbench::planners
