// The DWA planner end to end on synthetic scans: velocity output inside the window, obstacle
// stops, the goal's side, degenerate scans, the registry, Reset.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "planners/dwa/dwa.h"
#include "planners/dwa/dwa_steps.h"
#include "planners/scan_points.h"
#include "planners/registry.h"
#include "tests/common/planner_call.h"

namespace depbench::planners {
namespace {

using testing::Call;
using testing::kPi;

std::unique_ptr<Planner> Dwa() { return MakeDwaPlanner(DwaConfig{}); }

// The axle travel before the chosen arc first touches a return, and the travel its stop needs
// after holding the command for `hold_s`.
struct StopCheck {
  double contact = dwa::kInf;
  double stop = 0.0;
};
StopCheck CheckStop(const Call& c, const PlannerOutput& out, double hold_s) {
  const dwa::Footprint foot = dwa::FootprintOf(c.robot, DwaConfig{}.footprint_padding);
  const dwa::Arc arc(foot, out.v_mps, out.omega_radps);
  ScanPoints pts;
  pts.Update(c.scan, c.robot.lidar_mount);
  StopCheck s;
  for (const Vec2& q : pts.points()) s.contact = std::min(s.contact, arc.FirstContact(q).s);
  const dwa::Dynamics d{0.15, 0.70, 4.0, 8.0};
  s.stop = out.v_mps * (hold_s + 0.5 * dwa::BrakingTime(out.v_mps, out.omega_radps, d));
  return s;
}

TEST(DwaPlanner, RegisteredWithItsFields) {
  const std::unique_ptr<PlannerConfig> config =
      testing::RegisteredConfig("dwa", DwaFields().size());
  ASSERT_NE(config, nullptr);
  std::string error;
  EXPECT_EQ(std::get<double>(config->Get(static_cast<std::size_t>(config->FindField("v_max")))),
            0.225);
  EXPECT_FALSE(config->Set("v_samples", ParamValue(std::int64_t{1}), &error));  // at least 2
  DwaConfig none;
  none.alpha = none.beta = none.gamma = 0.0;
  EXPECT_FALSE(none.Validate(&error));
  EXPECT_NE(error.find("gamma"), std::string::npos);
}

// Open field, goal straight ahead, cruising at v_max: keep v_max, go straight.
TEST(DwaPlanner, OpenFieldKeepsCruising) {
  auto p = Dwa();
  Call c;
  c.velocity = {0.225, 0.0};
  c.time_s = 1.0;
  p->Plan(c.Input());
  c.time_s += 1.0 / 5.5;
  const PlannerOutput out = c.Run(*p);
  EXPECT_EQ(out.motion, Motion::kVelocity);
  EXPECT_NEAR(out.v_mps, 0.225, 1e-12);
  EXPECT_NEAR(out.omega_radps, 0.0, 1e-12);
  EXPECT_EQ(p->diagnostics().mode, "dwa");
  EXPECT_NEAR(p->diagnostics().Scalar("window_s"), 1.0 / 5.5, 1e-9);
  // The target shown is the end of the chosen arc: dist_max = 1 m straight ahead.
  EXPECT_NEAR(out.target.x(), 1.0, 1e-12);
  EXPECT_NEAR(out.target.y(), 0.0, 1e-12);
}

// From rest the first window is one control period wide: v <= 1.2 m/s^2 * 0.02 s.
TEST(DwaPlanner, FirstWindowIsOneControlPeriod) {
  auto p = Dwa();
  Call c;
  const PlannerOutput out = c.Run(*p);
  EXPECT_NEAR(p->diagnostics().Scalar("window_s"), 0.02, 1e-12);
  EXPECT_LE(out.v_mps, 0.024 + 1e-12);
  EXPECT_GT(out.v_mps, 0.0);
}

// The goal to the left: the chosen yaw rate turns left (and right for a goal to the right).
TEST(DwaPlanner, TurnsTowardTheGoal) {
  for (const double side : {1.0, -1.0}) {
    auto p = Dwa();
    Call c;
    c.goal = Pose2{0.0, 5.0 * side, 0.0};
    c.velocity = {0.1, 0.0};
    c.time_s = 1.0;
    p->Plan(c.Input());
    c.time_s += 0.2;
    const PlannerOutput out = c.Run(*p);
    EXPECT_GT(out.omega_radps * side, 0.2) << side;
  }
}

// A wall across the way 0.1 m beyond the body's front (the LiDAR sees it at 0.4 m): at
// 0.225 m/s the stop needs 0.225 (0.182 + 0.09375) = 0.062 m, more than the 0.05 m left after
// the padding; every forward arc that runs into it is refused, and the chosen v stays low.
TEST(DwaPlanner, WallAheadIsNotDrivenInto) {
  auto p = Dwa();
  Call c;
  testing::CastWall(&c.scan, Vec2(0.4, -3.0), Vec2(0.4, 3.0));
  c.velocity = {0.225, 0.0};
  c.time_s = 1.0;
  p->Plan(c.Input());
  c.time_s += 1.0 / 5.5;
  const PlannerOutput out = c.Run(*p);
  EXPECT_LT(out.v_mps, 0.225);
  // Whatever it chose can stop short of the wall: the chosen arc's contact is beyond its stop.
  const StopCheck s = CheckStop(c, out, 1.0 / 5.5);
  EXPECT_GE(s.contact, s.stop);
  EXPECT_GT(p->diagnostics().polylines[1].line_count(), 0u);  // inadmissible arcs published
}

// Returns 1 cm outside the bare body on every side (inside the 5 cm padding), the estimate
// at 0.225 m/s forward, t = 1 s: the boxed-in call of the tests below.
Call BoxedIn() {
  Call c;
  testing::CastWall(&c.scan, Vec2(0.31, -1.0), Vec2(0.31, 1.0));    // front at 0.66 from axle
  testing::CastWall(&c.scan, Vec2(-0.51, -1.0), Vec2(-0.51, 1.0));  // rear at -0.16
  testing::CastWall(&c.scan, Vec2(-1.0, 0.41), Vec2(1.0, 0.41));
  testing::CastWall(&c.scan, Vec2(-1.0, -0.41), Vec2(1.0, -0.41));
  c.velocity = {0.225, 0.0};
  c.time_s = 1.0;
  return c;
}

// Boxed in: walls touching the padded footprint all round. Nothing moving is admissible
// except standing still; when the window does not hold (0, 0) the planner brakes.
TEST(DwaPlanner, BrakesWhenNothingIsAdmissible) {
  auto p = Dwa();
  Call c = BoxedIn();
  p->Plan(c.Input());
  c.time_s += 1.0 / 5.5;
  const PlannerOutput out = c.Run(*p);
  EXPECT_EQ(p->diagnostics().mode, "brake");
  EXPECT_EQ(out.motion, Motion::kVelocity);
  // 0.225 m/s = 1.5 rad/s on both wheels; 8 rad/s^2 over 0.1818 s takes 1.4545 off.
  EXPECT_NEAR(out.v_mps, 0.225 * (1.0 - 8.0 / 5.5 / 1.5), 1e-9);
  EXPECT_NEAR(out.omega_radps, 0.0, 1e-12);
}

// window_centre: the brake (and the window) starts from the previous command while the
// estimate still lags it; from the estimate when the command is out of its reach. Boxed in as
// above, planning every 25 ms (a 40 Hz scan) with the estimate stuck at 0.225 m/s.
TEST(DwaPlanner, WindowCentreOnTheCommandBrakesFromIt) {
  for (const DwaWindowCentre centre : {DwaWindowCentre::kOdometry, DwaWindowCentre::kCommand}) {
    DwaConfig config;
    config.window_centre = centre;
    config.window_period_min = 0.0;  // T = the time since the last plan, as this test computes
    auto p = MakeDwaPlanner(config);
    Call c = BoxedIn();
    // First plan: T = the 0.02 s control period, 1.2 m/s^2 * 0.02 s = 0.024 m/s off.
    const PlannerOutput first = c.Run(*p);
    EXPECT_EQ(p->diagnostics().mode, "brake");
    EXPECT_NEAR(first.v_mps, 0.201, 1e-9);
    c.time_s += 0.025;  // T = 0.025 s: 0.03 m/s off
    const PlannerOutput second = c.Run(*p);
    EXPECT_EQ(p->diagnostics().mode, "brake");
    if (centre == DwaWindowCentre::kOdometry) {
      EXPECT_NEAR(p->diagnostics().Scalar("window_v"), 0.225, 1e-12);
      EXPECT_NEAR(second.v_mps, 0.195, 1e-9);  // from the stale estimate again
    } else {
      // 0.201 is 0.16 rad/s of wheel from 0.225, within 8 rad/s^2 * (0.025 + 2 * 0.02) s.
      EXPECT_NEAR(p->diagnostics().Scalar("window_v"), 0.201, 1e-12);
      EXPECT_NEAR(second.v_mps, 0.171, 1e-9);
    }
    // Backing at 0.1 m/s (a recovery's override): 0.271 m/s = 1.81 rad/s of wheel from the
    // command, beyond the 0.52 rad/s reach, so the estimate is the centre in both modes.
    c.velocity = {-0.1, 0.0};
    c.time_s += 0.025;
    const PlannerOutput third = c.Run(*p);
    EXPECT_NEAR(p->diagnostics().Scalar("window_v"), -0.1, 1e-12);
    EXPECT_NEAR(third.v_mps, 0.0, 1e-12);
  }
}

// window_period_min: between plans the window is taken over at least 0.1 s however soon the
// next scan comes. Boxed in as above: the first plan keeps the 0.02 s control period (1.2
// m/s^2 * 0.02 s = 0.024 m/s off 0.225); the one 25 ms later brakes 1.2 * 0.1 = 0.12 m/s off
// the estimate, still 0.225 m/s.
TEST(DwaPlanner, WindowPeriodMinWidensTheWindow) {
  DwaConfig config;
  config.window_period_min = 0.1;
  auto p = MakeDwaPlanner(config);
  Call c = BoxedIn();
  const PlannerOutput first = c.Run(*p);
  EXPECT_NEAR(p->diagnostics().Scalar("window_s"), 0.02, 1e-12);
  EXPECT_NEAR(first.v_mps, 0.201, 1e-9);
  c.time_s += 0.025;
  const PlannerOutput second = c.Run(*p);
  EXPECT_EQ(p->diagnostics().mode, "brake");
  EXPECT_NEAR(p->diagnostics().Scalar("window_s"), 0.1, 1e-12);
  EXPECT_NEAR(second.v_mps, 0.105, 1e-9);
  // A gap longer than the floor is the window's interval as before.
  c.time_s += 0.2;
  p->Plan(c.Input());
  EXPECT_NEAR(p->diagnostics().Scalar("window_s"), 0.2, 1e-12);
}

TEST(DwaPlanner, FiniteOnDegenerateScans) {
  for (const Scan& scan : testing::DegenerateScans()) {
    auto p = Dwa();
    Call c;
    c.scan = scan;
    c.velocity = {0.1, 0.2};
    const PlannerOutput a = c.Run(*p);
    c.time_s = 0.2;
    const PlannerOutput b = c.Run(*p);
    EXPECT_TRUE(IsFinite(a)) << scan.size();
    EXPECT_TRUE(IsFinite(b)) << scan.size();
    EXPECT_GE(b.v_mps, 0.0);
  }
  // An empty scan stops: nothing seen, nothing known to be free.
  auto p = Dwa();
  Call c;
  c.scan = Scan{};
  EXPECT_EQ(c.Run(*p).motion, Motion::kStop);
}

TEST(DwaPlanner, FiniteOnBadInput) {
  auto p = Dwa();
  Call c;
  c.pose.x = testing::kNaN;
  EXPECT_EQ(c.Run(*p).motion, Motion::kStop);
  EXPECT_TRUE(IsFinite(c.Run(*p)));
  Call d;
  d.velocity = {testing::kInf, testing::kNaN};  // treated as standing
  d.limits.control_period_s = 0.0;
  EXPECT_EQ(d.Run(*p).motion, Motion::kStop);
  Call e;
  e.velocity = {testing::kInf, testing::kNaN};
  e.time_s = testing::kNaN;
  EXPECT_TRUE(IsFinite(e.Run(*p)));
}

// A 270 deg scanner, a wall 0.05 m beyond the padded front: straight ahead only
// v (0.2 + v / 2.4) <= 0.05, v <= 0.181 m/s, can stop; the choice stops in time.
TEST(DwaPlanner, Works270DegreeScan) {
  auto p = Dwa();
  Call c;
  c.scan = testing::Scan270(271);
  testing::CastWall(&c.scan, Vec2(0.4, -3.0), Vec2(0.4, 3.0));
  c.goal = Pose2{5.0, 0.0, 0.0};
  c.velocity = {0.1, 0.0};
  c.time_s = 1.0;
  p->Plan(c.Input());
  c.time_s += 0.2;
  const PlannerOutput out = c.Run(*p);
  EXPECT_TRUE(IsFinite(out));
  const StopCheck s = CheckStop(c, out, 0.2);
  EXPECT_LT(s.contact, 1.0);  // it does see the wall on its arc
  EXPECT_GE(s.contact, s.stop);
  EXPECT_GT(out.v_mps, 0.0);
}

TEST(DwaPlanner, ResetRepeatsTheRun) {
  auto p = Dwa();
  Call c;
  testing::CastPost(&c.scan, Vec2(1.5, 0.2), 0.3);
  std::vector<double> first;
  for (int k = 0; k < 5; ++k) {
    c.time_s = k / 5.5;
    c.velocity = {0.04 * k, 0.0};
    first.push_back(c.Run(*p).omega_radps);
  }
  p->Reset();
  for (int k = 0; k < 5; ++k) {
    c.time_s = k / 5.5;
    c.velocity = {0.04 * k, 0.0};
    EXPECT_EQ(c.Run(*p).omega_radps, first[static_cast<std::size_t>(k)]);
  }
}

TEST(DwaPlanner, PublishesArcsWithScores) {
  auto p = Dwa();
  Call c;
  c.velocity = {0.1, 0.0};
  c.time_s = 1.0;
  p->Plan(c.Input());
  c.time_s += 0.2;
  c.Run(*p);
  const Diagnostics& d = p->diagnostics();
  ASSERT_EQ(d.polylines.size(), 3u);
  EXPECT_EQ(d.polylines[0].role, Role::kCandidate);
  EXPECT_EQ(d.polylines[2].role, Role::kChosen);
  EXPECT_EQ(d.polylines[2].line_count(), 1u);
  EXPECT_GT(d.polylines[0].line_count(), 10u);
  // The chosen arc's value is the best score among the candidates.
  double best = -1.0;
  for (double v : d.polylines[0].values) best = std::max(best, v);
  EXPECT_EQ(d.polylines[2].values[0], best);
  EXPECT_EQ(d.Scalar("score"), best);
}

}  // namespace
}  // namespace depbench::planners
