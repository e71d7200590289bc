// The DEP planner end to end on synthetic scans: choices, fallback, parameters, Reset,
// degenerate input. Expected numbers are worked out in the comments (LiDAR frame first,
// then + the mount).
#include "planners/dep/dep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "planners/dep/dep_steps.h"
#include "planners/registry.h"
#include "tests/common/configured_planner.h"
#include "tests/dep/dep_scans.h"

namespace depbench::planners {
namespace {

using dep::Candidate;
using dep_test::Deg;
using dep_test::EmptyScan;
using dep_test::SetArc;
using dep_test::SetWallX;

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-9;

// DEP's diagnostics layers read back into the shape of its cycle (what the tests check).
struct DepView {
  std::string mode;
  bool goal_visible = false;
  double chosen_direction = 0.0;
  std::vector<Vec2> evasion_left;
  std::vector<Vec2> evasion_right;
  std::vector<dep::Candidate> candidates;
};

DepView View(const Diagnostics& d) {
  DepView v;
  v.mode = d.mode;
  v.goal_visible = d.Scalar("goal_visible") == 1.0;
  v.chosen_direction = d.Scalar("bearing");
  v.evasion_left = d.FindPoints("evasion_left")->points;
  v.evasion_right = d.FindPoints("evasion_right")->points;
  const PointLayer& c = *d.FindPoints("candidates");
  EXPECT_EQ(c.columns, (std::vector<std::string>{"j_dist", "j_angle", "j_visit", "cost", "is_goal"}));
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    v.candidates.push_back({c.points[i], c.value(i, 0), c.value(i, 1), c.value(i, 3),
                            c.value(i, 4) == 1.0, c.value(i, 2)});
  }
  return v;
}

struct Rig : testing::ConfiguredPlanner {
  Rig() : ConfiguredPlanner(DepDefaultConfig()) {}
  Scan scan = EmptyScan(360);
  Pose2 pose;
  Pose2 goal{5.0, 0.0, 0.0};
  RobotGeometry robot;  // width 0.8, mount (0.35, 0, 0): C_min 1.5, d_int 0.75
  Twist2 velocity;
  DriveLimits limits;
  double time_s = 0.0;

  PlannerOutput Plan() {
    return planner->Plan(PlannerInput{scan, pose, goal, robot, time_s, velocity, limits});
  }
  DepView diag() const { return View(planner->diagnostics()); }
  std::string mode() const { return planner->diagnostics().mode; }
};

// Wall x = 1 in the LiDAR frame seen by beams -45..45 deg (ranges 1 / cos a): one obstacle
// straddling beam 0, edges i_R = 315 (-45 deg) and i_L = 45, both at sqrt(2), edge points
// (1, +-1). One segment 45 -> 315, gamma 270 deg >= pi: valid.
void WallAhead(Rig* rig) { SetWallX(&rig->scan, 1.0, -45, 45); }

// J_visit of each evasion candidate of the last plan (the goal left out).
std::vector<double> EvasionVisitCosts(const Rig& rig) {
  std::vector<double> j;
  for (const Candidate& c : rig.diag().candidates) {
    if (!c.is_goal) j.push_back(c.j_visit);
  }
  return j;
}

TEST(DepPlanner, RegisteredAfterDirect) {
  const std::vector<PlannerInfo>& all = AllPlanners();
  ASSERT_GE(all.size(), 2u);
  EXPECT_EQ(all[0].name, "direct");
  EXPECT_EQ(all[1].name, "dep");
  std::string error;
  EXPECT_NE(CreatePlanner("dep", {}, &error), nullptr);
}

TEST(DepPlanner, NoObstacleGoesToTheGoal) {
  Rig rig;
  const PlannerOutput out = rig.Plan();
  EXPECT_EQ(out.target, Vec2(5.0, 0.0));
  EXPECT_TRUE(out.target_is_goal);
  EXPECT_EQ(out.motion, Motion::kTrack);
  EXPECT_EQ(rig.mode(), "goal");
  EXPECT_TRUE(rig.diag().goal_visible);
  ASSERT_EQ(rig.diag().candidates.size(), 1u);
  EXPECT_NEAR(rig.diag().candidates[0].j_dist, 1.25, kTol);  // (5 + 0) / (2 * 2)
}

TEST(DepPlanner, WallAheadChoosesTheEvasionPointNearerTheGoal) {
  // P_L = edge + 0.75 (-sin 45, cos 45) = (1 - 0.530330, 1 + 0.530330) = (0.469670, 1.530330)
  // in the LiDAR frame, + mount (0.35, 0) = (0.819670, 1.530330); P_R = (0.819670, -1.530330).
  // Goal (5, 0.5), axle at the origin:
  //   P_L: J_dist = (|P_L| 1.736021 + |G - P_L| 4.305431) / 4 = 1.510363,
  //        J_angle = atan2(1.530330, 0.819670) / pi = 1.079063 / pi = 0.343476,
  //        J = 1.510363 + 0.5 * 0.343476 = 1.682101.
  //   P_R: J_dist = (1.736021 + |G - P_R| 4.647300) / 4 = 1.595830, same J_angle: 1.767569.
  Rig rig;
  WallAhead(&rig);
  rig.goal = Pose2{5.0, 0.5, 0.0};
  const PlannerOutput out = rig.Plan();
  const DepView d = rig.diag();
  EXPECT_FALSE(d.goal_visible);  // 4.68 > 1.0 and the wall crosses the corridor
  ASSERT_EQ(d.evasion_left.size(), 1u);
  ASSERT_EQ(d.evasion_right.size(), 1u);
  EXPECT_NEAR(d.evasion_left[0].x(), 0.8196699141100894, kTol);
  EXPECT_NEAR(d.evasion_left[0].y(), 1.5303300858899107, kTol);
  EXPECT_NEAR(d.evasion_right[0].x(), 0.8196699141100894, kTol);
  EXPECT_NEAR(d.evasion_right[0].y(), -1.5303300858899107, kTol);
  ASSERT_EQ(d.candidates.size(), 2u);
  EXPECT_NEAR(d.candidates[0].j_dist, 1.510363106991846, kTol);
  EXPECT_NEAR(d.candidates[0].j_angle, 0.343476484460099, kTol);
  EXPECT_NEAR(d.candidates[0].cost, 1.6821013492218955, kTol);
  EXPECT_NEAR(d.candidates[1].cost, 1.7675685639951577, kTol);
  EXPECT_EQ(out.target, d.evasion_left[0]);
  EXPECT_FALSE(out.target_is_goal);
  EXPECT_EQ(out.motion, Motion::kTrack);  // 61.8 deg off the heading, under pi/2
  EXPECT_NEAR(d.chosen_direction, 1.0790632002606957, kTol);
  EXPECT_EQ(rig.mode(), "evasion");
}

TEST(DepPlanner, MountOffsetMovesTheEvasionPoints) {
  Rig rig;
  WallAhead(&rig);
  rig.Plan();
  const Vec2 l35 = rig.diag().evasion_left[0];
  // Mount at the axle: the LiDAR-frame points themselves, (0.469670, +-1.530330).
  rig.robot.lidar_mount = Pose2{0.0, 0.0, 0.0};
  rig.Plan();
  EXPECT_NEAR(rig.diag().evasion_left[0].x(), 0.4696699141100894, kTol);
  EXPECT_NEAR(rig.diag().evasion_left[0].y(), 1.5303300858899107, kTol);
  EXPECT_NEAR(l35.x() - rig.diag().evasion_left[0].x(), 0.35, kTol);
  // Mount yawed by pi/2: LiDAR-frame (x, y) -> robot frame (0.35 - y, x):
  // P_L = (0.35 - 1.530330, 0.469670) = (-1.180330, 0.469670),
  // P_R = (0.35 + 1.530330, 0.469670) = (1.880330, 0.469670).
  rig.robot.lidar_mount = Pose2{0.35, 0.0, kPi / 2.0};
  rig.Plan();
  EXPECT_NEAR(rig.diag().evasion_left[0].x(), -1.1803300858899108, kTol);
  EXPECT_NEAR(rig.diag().evasion_left[0].y(), 0.4696699141100899, kTol);
  EXPECT_NEAR(rig.diag().evasion_right[0].x(), 1.8803300858899107, kTol);
  EXPECT_NEAR(rig.diag().evasion_right[0].y(), 0.4696699141100899, kTol);
}

// Posts at range d: left post 30..35 deg, right post -35..-30 deg; front gap chord = d.
void Posts(Rig* rig, double d) {
  SetArc(&rig->scan, 30, 35, d);
  SetArc(&rig->scan, -35, -30, d);
}

TEST(DepPlanner, GapJustWiderThanCMinLetsTheGoalThrough) {
  // d = 1.51: front chord 1.51 >= 1.5, valid; both segments give points (2 pairs). The
  // nearest post points (beams +-30) lie 1.51 sin 30 = 0.755 >= 0.75 off the axis: the
  // corridor to the goal (5, 0) is free, the goal is a candidate with
  // J = (5 + 0) / 4 + 0 = 1.25, below the front P_L's 1.251152 + 0.5 * 0.016503 = 1.259404.
  Rig rig;
  Posts(&rig, 1.51);
  const PlannerOutput out = rig.Plan();
  EXPECT_TRUE(rig.diag().goal_visible);
  EXPECT_EQ(rig.diag().evasion_left.size(), 2u);
  // goal + 2 x 2 + the front gap's middle (gap_middle; the back segment, gamma >= pi, has
  // none): chord returns (1.51 cos30, +-0.755) in the LiDAR frame, middle (1.307699, 0) + the
  // 0.35 m mount = (1.657699, 0) on the axis, clear of both posts (0.755 > 0.4 + 0.1):
  // J = (1.657699 + 3.342301) / 4 + 0 = 1.25, a tie the goal wins as the earlier candidate.
  ASSERT_EQ(rig.diag().candidates.size(), 6u);
  EXPECT_FALSE(rig.diag().candidates[5].is_goal);
  EXPECT_NEAR(rig.diag().candidates[5].point.x(), 0.35 + 1.51 * std::cos(kPi / 6.0), kTol);
  EXPECT_NEAR(rig.diag().candidates[5].point.y(), 0.0, kTol);
  EXPECT_NEAR(rig.diag().candidates[5].cost, 1.25, kTol);
  EXPECT_TRUE(rig.diag().candidates[0].is_goal);
  EXPECT_NEAR(rig.diag().candidates[0].cost, 1.25, kTol);
  // Front pair: P_L beside i_L = 330, (2.032698, -0.105481) (see the steps test).
  EXPECT_NEAR(rig.diag().evasion_left[1].x(), 2.0326983597145025, kTol);
  EXPECT_NEAR(rig.diag().evasion_left[1].y(), -0.10548094716167095, kTol);
  EXPECT_NEAR(rig.diag().candidates[3].cost, 1.2594037767374109, kTol);
  EXPECT_TRUE(out.target_is_goal);
  EXPECT_EQ(rig.mode(), "goal");
}

TEST(DepPlanner, GapJustNarrowerThanCMinSendsTheRobotRound) {
  // d = 1.49: front chord 1.49 < 1.5, invalid; 1.49 sin 30 = 0.745 < 0.75 blocks the
  // corridor and 4.65 > 1.49: goal hidden. Only the back segment 35 -> 325 is left:
  // P_L = (1.49 cos35 - 0.75 sin35, 1.49 sin35 + 0.75 cos35) + (0.35, 0)
  //     = (1.220526 - 0.430181 + 0.35, 0.854629 + 0.614364) = (1.140354, 1.468993).
  Rig rig;
  Posts(&rig, 1.49);
  const PlannerOutput out = rig.Plan();
  EXPECT_FALSE(rig.diag().goal_visible);
  ASSERT_EQ(rig.diag().evasion_left.size(), 1u);
  EXPECT_NEAR(rig.diag().evasion_left[0].x(), 1.140354218727313, kTol);
  EXPECT_NEAR(rig.diag().evasion_left[0].y(), 1.4689929233798025, kTol);
  EXPECT_NEAR(rig.diag().evasion_right[0].y(), -1.4689929233798025, kTol);
  EXPECT_FALSE(out.target_is_goal);
  EXPECT_EQ(rig.mode(), "evasion");
  EXPECT_NEAR(std::abs(out.target.y()), 1.4689929233798025, kTol);
}

// Asymmetric wall x = 1, beams -56..45 deg, LiDAR at the axle. Edges: i_L = 45 at sqrt 2,
// i_R = 304 (-56 deg) at 1 / cos 56 = 1.788292.
//   P_L = (1 - 0.530330, 1 + 0.530330) = (0.469670, 1.530330), bearing 72.94 deg;
//   P_R = (1 - 0.75 sin 56, -1.482561 - 0.75 cos 56) = (0.378222, -1.901956), -78.75 deg.
// Goal (1.5, -4), robot heading 0:
//   P_L: J_dist = (1.600781 + 5.625814) / 4 = 1.806568, J_angle = 0.405213
//   P_R: J_dist = (1.939196 + 2.379114) / 4 = 1.079578, J_angle = 0.437516
// The right way round is shorter, the left one is the smaller turn.
Rig AsymmetricWall() {
  Rig rig;
  rig.robot.lidar_mount = Pose2{0.0, 0.0, 0.0};
  SetWallX(&rig.scan, 1.0, -56, 45);
  rig.goal = Pose2{1.5, -4.0, 0.0};
  return rig;
}

TEST(DepPlanner, WithoutTheAngleTermTheShorterRouteWins) {
  Rig rig = AsymmetricWall();
  ASSERT_TRUE(rig.Configure({{"w_angle", 0.0}}, nullptr));
  const PlannerOutput out = rig.Plan();
  ASSERT_EQ(rig.diag().candidates.size(), 2u);
  EXPECT_NEAR(rig.diag().candidates[0].cost, 1.8065676138457873, kTol);  // 1 * J_dist
  EXPECT_NEAR(rig.diag().candidates[1].cost, 1.0795775108669547, kTol);
  EXPECT_EQ(out.target, rig.diag().evasion_right[0]);
}

TEST(DepPlanner, WithoutTheDistanceTermTheSmallerTurnWins) {
  Rig rig = AsymmetricWall();
  ASSERT_TRUE(rig.Configure({{"w_dist", 0.0}}, nullptr));
  const PlannerOutput out = rig.Plan();
  EXPECT_NEAR(rig.diag().candidates[0].cost, 0.5 * 0.405213070720013, kTol);  // 0.5 J_angle
  EXPECT_NEAR(rig.diag().candidates[1].cost, 0.5 * 0.43751620853105655, kTol);
  EXPECT_EQ(out.target, rig.diag().evasion_left[0]);
}

TEST(DepPlanner, PaperWeightsFavourTheShorterRouteHere) {
  // P_L: 1.806568 + 0.5 * 0.405213 = 2.009174; P_R: 1.079578 + 0.5 * 0.437516 = 1.298336.
  Rig rig = AsymmetricWall();
  const PlannerOutput out = rig.Plan();
  EXPECT_NEAR(rig.diag().candidates[0].cost, 2.0091741492057937, kTol);
  EXPECT_NEAR(rig.diag().candidates[1].cost, 1.298335615132483, kTol);
  EXPECT_EQ(out.target, rig.diag().evasion_right[0]);
}

TEST(DepPlanner, GoalVisibleByNearnessAlone) {
  // LiDAR at the axle; one point at 60 deg, 0.7 m: (0.35, 0.606218). Goal (0.5, 0):
  // (a) 0.5 < 0.7; (b) along 0.35 in [0, 0.5], lateral 0.606 < 0.75: blocked.
  Rig rig;
  rig.robot.lidar_mount = Pose2{0.0, 0.0, 0.0};
  rig.scan.ranges[60] = 0.7;
  rig.goal = Pose2{0.5, 0.0, 0.0};
  const PlannerOutput out = rig.Plan();
  EXPECT_TRUE(rig.diag().goal_visible);
  EXPECT_TRUE(out.target_is_goal);
  EXPECT_EQ(out.target, Vec2(0.5, 0.0));
}

TEST(DepPlanner, GoalVisibleByFreeCorridorAlone) {
  // Points (0, 1) and (0.5, 0.866): goal (3, 0) is further (3 > 1) but the corridor is free.
  Rig rig;
  rig.robot.lidar_mount = Pose2{0.0, 0.0, 0.0};
  rig.scan.ranges[90] = 1.0;
  rig.scan.ranges[60] = 1.0;
  rig.goal = Pose2{3.0, 0.0, 0.0};
  const PlannerOutput out = rig.Plan();
  EXPECT_TRUE(rig.diag().goal_visible);
  EXPECT_TRUE(rig.diag().candidates[0].is_goal);
  EXPECT_GT(rig.diag().candidates.size(), 1u);  // the evasion points stay candidates
  EXPECT_TRUE(out.target_is_goal);
}

// A U in the LiDAR frame: side walls y = +-half for x in [-3, 1], closed end x = 1 (beam
// angles whole degrees), ranges to the nearest wall.
void SetU(Rig* rig, double half) {
  for (int i = 0; i < 360; ++i) {
    const double a = Deg(i);
    double best = std::numeric_limits<double>::infinity();
    if (std::cos(a) > 1e-12 && std::abs(std::tan(a)) <= half) best = 1.0 / std::cos(a);
    if (std::abs(std::sin(a)) > 1e-12) {
      const double t = half / std::abs(std::sin(a));
      const double x = t * std::cos(a);
      if (x >= -3.0 && x <= 1.0) best = std::min(best, t);
    }
    if (std::isfinite(best)) rig->scan.ranges[static_cast<std::size_t>(i)] = best;
  }
}

TEST(DepPlanner, InsideAUTheWayOutBehindIsTakenTurningOnTheSpot) {
  // LiDAR frame: side walls y = +-0.95 for x in [-3, 1], closed end x = 1. Within d_max the
  // walls are seen from -151 to 151 deg (0.95 / sin 151 = 1.959532 <= 2, 152 deg: 2.0236):
  // one obstacle straddling beam 0, one segment 151 -> 209 deg, gamma 58 deg, chord
  // 2 * 1.959532 * sin 29 = 1.9 >= 1.5: valid, behind. Goal (5, 0) beyond the closed end.
  // P_L = (1.959532 cos151 - 0.75 sin151 + 0.35, 0.95 + 0.75 cos151) = (-1.727453, 0.294035).
  Rig rig;
  SetU(&rig, 0.95);
  const PlannerOutput out = rig.Plan();
  EXPECT_FALSE(rig.diag().goal_visible);
  ASSERT_EQ(rig.diag().evasion_left.size(), 1u);
  EXPECT_NEAR(rig.diag().evasion_left[0].x(), -1.7274525826926048, 1e-9);
  EXPECT_NEAR(rig.diag().evasion_left[0].y(), 0.2940352196454532, 1e-9);
  // Turning 180 deg about the axle, the inflated corner (hypot(0.65 + 0.1, 0.4 + 0.1) =
  // 0.901 m) stays inside the walls 0.95 m off, so P_L, P_R and the chord's middle
  // (1.959532 cos151 + 0.35, 0) = (-1.363845, 0) are all candidates. Costs (Eq. (25)):
  // middle (1.363845 + 6.363845) / 4 + 0.5 * 1 = 2.431923; P_L (1.752300 + 6.733880) / 4
  // + 0.5 * 170.34 / 180 = 2.594710 (P_R the same by symmetry): the middle, straight behind.
  ASSERT_EQ(rig.diag().candidates.size(), 3u);
  EXPECT_NEAR(rig.diag().candidates[2].cost, 2.431922683753926, 1e-9);
  EXPECT_NEAR(rig.diag().candidates[0].cost, 2.594710254057769, 1e-9);
  EXPECT_NEAR(out.target.x(), -1.3638453675078521, 1e-9);
  EXPECT_NEAR(out.target.y(), 0.0, 1e-9);
  EXPECT_EQ(out.motion, Motion::kRotateInPlace);  // 180 deg off the heading
  EXPECT_EQ(rig.mode(), "evasion");
}

// The same U 0.9 m wide each side: the inflated corner (0.901 m) would graze the walls by
// 1 mm at the quarter turn, so no turn toward the way out is reachable with the default
// margin. The fallback then checks the turn with the bare body (corner 0.763 m): clear.
TEST(DepPlanner, InsideANarrowUTheTurnIsCheckedExactly) {
  Rig rig;
  SetU(&rig, 0.9);
  const PlannerOutput out = rig.Plan();
  EXPECT_TRUE(rig.diag().candidates.empty());
  EXPECT_EQ(rig.mode(), "turn-widest");
  EXPECT_EQ(out.motion, Motion::kRotateInPlace);
}

TEST(DepPlanner, NoCandidateTurnsTowardTheWidestOpening) {
  // Ring at 1 m with a 20 deg hole behind (beams 170..190 no return): edges 169 and 191,
  // chord 2 sin 11 = 0.382 < 1.5: invalid; goal (5, 0) hidden by the ring. The opening's
  // middle is 169 + 11 = 180 deg: target = LiDAR + 2 (cos pi, sin pi) = (-1.65, 0),
  // bearing pi from the axle: turn on the spot.
  // The turn itself would not fit: the front corner, hypot(0.65, 0.4) = 0.763 m from the
  // axle, sweeps out to 0.35 + 0.763 = 1.113 m from the LiDAR, past the 1 m ring. With the
  // reachability test on (default) the turn is blocked: a stop, same target.
  Rig rig;
  ASSERT_TRUE(rig.Configure({{"backout_distance", 0.0}}, nullptr));  // else it backs out
  SetArc(&rig.scan, -169, 169, 1.0);
  const PlannerOutput blocked = rig.Plan();
  EXPECT_EQ(rig.mode(), "blocked-turn");
  EXPECT_EQ(blocked.motion, Motion::kStop);
  EXPECT_NEAR(blocked.target.x(), -1.65, kTol);
  // The fallback rule itself, without the test (reach_margin < 0: the paper's points).
  ASSERT_TRUE(rig.Configure({{"reach_margin", -1.0}}, nullptr));
  const PlannerOutput out = rig.Plan();
  EXPECT_TRUE(rig.diag().candidates.empty());
  EXPECT_EQ(rig.mode(), "turn-widest");
  EXPECT_NEAR(out.target.x(), -1.65, kTol);
  EXPECT_NEAR(out.target.y(), 0.0, kTol);
  EXPECT_EQ(out.motion, Motion::kRotateInPlace);
}

TEST(DepPlanner, NoCandidateDrivesIntoTheOpeningOnceAligned) {
  // Hole ahead (beams -10..10 free): middle 0 deg, target (0.35 + 2, 0), bearing 0 < 0.2.
  Rig rig;
  SetArc(&rig.scan, 11, 349, 1.0);
  const PlannerOutput out = rig.Plan();
  EXPECT_EQ(rig.mode(), "turn-widest");
  EXPECT_NEAR(out.target.x(), 2.35, kTol);
  EXPECT_NEAR(out.target.y(), 0.0, kTol);
  EXPECT_EQ(out.motion, Motion::kTrack);
}

TEST(DepPlanner, NoCandidateKeepsTheLastTargetWhileItIsFreeThenTurnsEnclosed) {
  Rig rig;
  // The paper's points (no reachability test, so no commitment and no arrival test): keep-last
  // as the corridor from the LiDAR alone decides it. KeepLastNeedsTheBodyToFit: with the test.
  ASSERT_TRUE(rig.Configure({{"reach_margin", -1.0}}, nullptr));
  WallAhead(&rig);
  rig.goal = Pose2{5.0, 0.5, 0.0};
  const Vec2 first = rig.Plan().target;  // P_L = (0.819670, 1.530330), as above
  // Ring at 1.9 m: enclosed, goal hidden, no candidate. The corridor to P_L from the LiDAR
  // is 1.600781 long; a ring point with along = 1.9 cos(phi) <= 1.600781 has phi >= 32.6 deg
  // and lateral 1.9 sin(phi) >= 1.02 > 0.75: free, so P_L is kept.
  rig.scan = EmptyScan(360);
  SetArc(&rig.scan, 0, 359, 1.9);
  PlannerOutput out = rig.Plan();
  EXPECT_EQ(rig.mode(), "keep-last");
  EXPECT_EQ(out.target, first);
  EXPECT_EQ(out.motion, Motion::kTrack);
  // Ring at 1 m (beam 100 at 1.2 m): points within 48.6 deg of the corridor's axis lie
  // inside it (sin(phi) < 0.75): blocked. No segment: turn toward the longest return,
  // 100 deg: target (0.35 + 2 cos100, 2 sin100) = (0.002704, 1.969616).
  SetArc(&rig.scan, 0, 359, 1.0);
  rig.scan.ranges[100] = 1.2;
  out = rig.Plan();
  EXPECT_EQ(rig.mode(), "enclosed");
  EXPECT_NEAR(out.target.x(), 0.002703644666139371, kTol);
  EXPECT_NEAR(out.target.y(), 1.969615506024416, kTol);
  EXPECT_EQ(out.motion, Motion::kRotateInPlace);
}

// Same first cycle with the reachability test on (commitment off): at the 1.9 m ring the
// LiDAR corridor to P_L is free, but the body would not fit at P_L: the line from the axle
// moved on by front + margin = 0.75 m ends at (0.819670, 1.530330) * (1 + 0.75 / 1.736021) =
// (1.173786, 2.191525), 2.34 m from the LiDAR, past the ring. Not kept: enclosed.
TEST(DepPlanner, KeepLastNeedsTheBodyToFitAtTheTarget) {
  Rig rig;
  ASSERT_TRUE(rig.Configure({{"commit_bonus", 0.0}}, nullptr));
  WallAhead(&rig);
  rig.goal = Pose2{5.0, 0.5, 0.0};
  ASSERT_NEAR(rig.Plan().target.x(), 0.8196699141100894, 1e-9);
  rig.scan = EmptyScan(360);
  SetArc(&rig.scan, 0, 359, 1.9);
  rig.Plan();
  EXPECT_EQ(rig.mode(), "enclosed");
}

// A ring at 1.25 m (LiDAR frame) round the robot with one opening ahead, beams -29..29 deg
// free: one obstacle {30, 330}, one segment 330 -> 30, gamma 60 deg, chord 2 * 1.25 * sin 30
// = 1.25 m. C_min(eps) = 0.8 + 2 eps: 1.5 at the paper's 0.35 (invalid), 1.4, 1.3 at 0.30 and
// 0.25 (invalid), 1.2 at 0.20 (valid). The goal (5, 0) is hidden: the gap's edge returns
// (1.0825, +-0.625) lie inside the 0.75 m corridor.
void RingWithGap(Rig* rig) { SetArc(&rig->scan, 30, 330, 1.25); }

TEST(DepFootprint, EpsShrinksUntilTheGapQualifies) {
  Rig rig;
  RingWithGap(&rig);
  const PlannerOutput out = rig.Plan();
  EXPECT_FALSE(rig.diag().goal_visible);
  EXPECT_NEAR(rig.planner->diagnostics().Scalar("eps"), 0.2, kTol);
  ASSERT_EQ(rig.diag().evasion_left.size(), 1u);
  EXPECT_EQ(rig.mode(), "evasion");
  // The middle of the chord, (1.25 cos 30 + 0.35, 0) = (1.432532, 0), is on the axis and
  // reachable (the edges are 0.625 > 0.5 m off it): J = (1.432532 + 3.567468) / 4 = 1.25,
  // the cheapest candidate.
  EXPECT_NEAR(out.target.x(), 1.25 * std::cos(kPi / 6.0) + 0.35, kTol);
  EXPECT_NEAR(out.target.y(), 0.0, kTol);
  EXPECT_EQ(out.motion, Motion::kTrack);
}

TEST(DepFootprint, WithTheFloorAtEpsTheGapIsRefusedAsInThePaper) {
  Rig rig;
  std::string why;
  ASSERT_TRUE(rig.Configure({{"eps_floor", 0.35}}, &why)) << why;
  RingWithGap(&rig);
  rig.Plan();
  EXPECT_NEAR(rig.planner->diagnostics().Scalar("eps"), 0.35, kTol);
  EXPECT_TRUE(rig.diag().evasion_left.empty());
  EXPECT_TRUE(rig.diag().candidates.empty());
  EXPECT_EQ(rig.mode(), "turn-widest");
}

TEST(DepFootprint, AGapNarrowerThanTheBodyPlusTheFloorNeverQualifies) {
  // Ring at 0.95 m: chord 0.95 < C_min(0.1) = 1.0: no level is valid, the fallback runs with
  // the floor's eps.
  Rig rig;
  SetArc(&rig.scan, 30, 330, 0.95);
  rig.Plan();
  EXPECT_NEAR(rig.planner->diagnostics().Scalar("eps"), 0.1, kTol);
  EXPECT_TRUE(rig.diag().candidates.empty());
}

TEST(DepPaperSwitches, NoCandidateWithoutTheFallbackStopsAndSaysSo) {
  Rig rig;
  std::string why;
  ASSERT_TRUE(rig.Configure({{"eps_floor", 0.35}, {"fallback_turn", false}}, &why)) << why;
  RingWithGap(&rig);
  const PlannerOutput out = rig.Plan();
  EXPECT_EQ(rig.mode(), "no-candidate");
  EXPECT_EQ(out.motion, Motion::kStop);
  EXPECT_TRUE(out.no_admissible_motion);
}

TEST(DepPaperSwitches, HalfPlaneGapsOffJudgesABackChordByEq18) {
  // One post ahead, beams -2..2 at 1 m: one segment from 2 round to 358 deg, gamma 356 deg,
  // chord 2 * sin(2 deg) = 0.0698 m. With the half-plane rule it is valid (evasion points);
  // without it, Eq. (18) refuses it and no evasion point is left.
  Rig rig;
  SetArc(&rig.scan, -2, 2, 1.0);
  rig.Plan();
  EXPECT_EQ(rig.diag().evasion_left.size(), 1u);
  std::string why;
  ASSERT_TRUE(rig.Configure({{"half_plane_gaps", false}, {"eps_floor", 0.35}}, &why)) << why;
  rig.Plan();
  EXPECT_TRUE(rig.diag().evasion_left.empty());
}

TEST(DepPlanner, AtTheGoalTheGoalIsKept) {
  // Goal 0.1 m ahead (< 0.15) with the wall in view: no evasion, the goal.
  Rig rig;
  WallAhead(&rig);
  rig.goal = Pose2{0.1, 0.0, 0.0};
  const PlannerOutput out = rig.Plan();
  EXPECT_EQ(rig.mode(), "goal-reached");
  EXPECT_TRUE(out.target_is_goal);
  EXPECT_EQ(out.motion, Motion::kTrack);
  EXPECT_TRUE(rig.diag().evasion_left.empty());
}

TEST(DepPlanner, TurningOnTheSpotLastsUntilAligned) {
  // No obstacle, so the target is the goal; only its bearing from the heading changes.
  Rig rig;
  const auto bearing_goal = [&](double bearing) {
    rig.goal = Pose2{3.0 * std::cos(bearing), 3.0 * std::sin(bearing), 0.0};
    return rig.Plan().motion;
  };
  EXPECT_EQ(bearing_goal(3.0), Motion::kRotateInPlace);  // 3.0 > pi/2: start turning
  EXPECT_EQ(bearing_goal(1.0), Motion::kRotateInPlace);  // 1.0 > 0.2: keep turning
  EXPECT_EQ(bearing_goal(0.1), Motion::kTrack);          // 0.1 <= 0.2: aligned, drive
  EXPECT_EQ(bearing_goal(1.0), Motion::kTrack);          // 1.0 <= pi/2: no new turn
  rig.planner->Reset();
  EXPECT_EQ(bearing_goal(3.0), Motion::kRotateInPlace);
  ASSERT_TRUE(rig.Configure({{"rotate_in_place_angle", kPi}}, nullptr));
  EXPECT_EQ(bearing_goal(3.0), Motion::kTrack);  // pi: the paper's pure PD
}

// ---- Line of sight, trail memory, commitment (ours, docs/dep.md) ----

// A post at 1 m on the left (beams 80..90) puts collision points within d_max; a wall at
// x = 3 in the LiDAR frame (beams -20..20, ranges 3 / cos a up to 3.19 m) lies beyond d_max.
// Goal (5, 0): 4.65 m from the LiDAR, farther than the post, so condition (a) fails. The
// post is 1 m to the side, outside the 0.75 m corridor: with collision points only (the
// paper) the goal is visible; the wall's returns at y = 0 lie inside the corridor before
// the goal (along 3 < 4.65), so with every return it is hidden.
TEST(DepSight, AWallBeyondDmaxHidesTheGoal) {
  for (const double sight : {1.0, 0.0}) {
    Rig rig;
    ASSERT_TRUE(rig.Configure({{"goal_line_of_sight", sight == 1.0}}, nullptr));
    SetArc(&rig.scan, 80, 90, 1.0);
    SetWallX(&rig.scan, 3.0, -20, 20);
    rig.Plan();
    EXPECT_EQ(rig.diag().goal_visible, sight == 0.0) << "goal_line_of_sight " << sight;
  }
}

// Three goal-mode cycles at x = 0, 1, 2, 3 m (empty scans) record the trail (0,0), (1,0),
// (2,0), (3,0) (spacing visit_radius / 3 = 0.667 m). At x = 3, heading pi, a wall 1 m ahead
// of the LiDAR gives P_L, P_R = (2.65 - 0.469670, -+1.530330) = (2.180330, -+1.530330).
// With visit_radius 2, trail points count once 2 m lie behind them: (0,0) and (1,0). Both
// points are 1.932610 m from (1, 0) < 2: J_visit = 1, cost + visit_weight * 1.
TEST(DepTrail, EvasionPointsNearTheOldTrailPayTheVisitCost) {
  const auto costs = [](double weight) {
    Rig rig;
    EXPECT_TRUE(rig.Configure(
        {{"visit_radius", 2.0}, {"visit_weight", weight}}, nullptr));
    rig.goal = Pose2{10.0, 0.0, 0.0};
    for (const double x : {0.0, 1.0, 2.0, 3.0}) {
      rig.pose = Pose2{x, 0.0, x < 3.0 ? 0.0 : kPi};
      if (x == 3.0) WallAhead(&rig);
      rig.Plan();
    }
    return rig.diag().candidates;
  };
  const std::vector<Candidate> on = costs(1.0);
  const std::vector<Candidate> off = costs(0.0);
  ASSERT_EQ(on.size(), off.size());
  ASSERT_GE(on.size(), 2u);
  for (std::size_t k = 0; k < on.size(); ++k) {
    if (on[k].is_goal) continue;
    EXPECT_NEAR(on[k].point.x(), 2.1803300858899105, 1e-6);
    EXPECT_EQ(on[k].j_visit, 1.0);
    EXPECT_EQ(off[k].j_visit, 0.0);
    EXPECT_NEAR(on[k].cost - off[k].cost, 1.0, 1e-12);
  }
}

// Shuttling 1 m cycles (empty scans, goal (10, 0)) at x = 0, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2
// records a trail point at each (each 1 m from the last, spacing 0.667 m), at path lengths
// 0, 1, ..., 10; then at x = 3 (path 11), heading pi, the wall of the test above gives
// P = (2.180330, -+1.530330). With visit_radius 2 the points of path <= 9 count: (1, 0) at
// paths 1, 3, 5, 7, 9 (1.932610 m from P) and (2, 0) at 2, 4, 6, 8 (1.540881 m), 9 in the
// disc; (0, 0) is 2.664 m away. 9 trail points over 6 per pass: J_visit = 1.5; with
// visit_cap 1, J_visit = 1 (the binary memory).
TEST(DepTrail, RepeatedPassesCostMoreUpToTheCap) {
  const auto visits = [](double cap) {
    Rig rig;
    EXPECT_TRUE(rig.Configure({{"visit_radius", 2.0}, {"visit_cap", cap}}, nullptr));
    rig.goal = Pose2{10.0, 0.0, 0.0};
    for (const double x : {0.0, 1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 1.0, 2.0}) {
      rig.pose = Pose2{x, 0.0, 0.0};
      rig.Plan();
    }
    rig.pose = Pose2{3.0, 0.0, kPi};
    WallAhead(&rig);
    rig.Plan();
    return EvasionVisitCosts(rig);
  };
  const std::vector<double> counted = visits(3.0);
  const std::vector<double> binary = visits(1.0);
  ASSERT_GE(counted.size(), 2u);
  ASSERT_EQ(counted.size(), binary.size());
  for (std::size_t k = 0; k < counted.size(); ++k) {
    EXPECT_NEAR(counted[k], 1.5, 1e-12);
    EXPECT_EQ(binary[k], 1.0);
  }
}

// Dwelling: x = 0 at t = 0 and x = 1 at t = 1 record two trail points; staying at x = 1
// for t = 4, 7, ..., 25 (eight cycles 3 s apart) records (1, 0) eight times more with
// dwell_time 3, none with 0. Then x = 2 (t = 26) and x = 3 (t = 27, heading pi, the wall):
// path 3, so only points of path <= 1 count: nine at (1, 0), in P's disc (1.932610 m < 2):
// J_visit = 9 / 6 = 1.5; without dwelling one point, J_visit = 1.
TEST(DepTrail, StayingPutIsRecordedAgainEveryDwellTime) {
  const auto visits = [](double dwell) {
    Rig rig;
    EXPECT_TRUE(rig.Configure({{"visit_radius", 2.0}, {"dwell_time", dwell}}, nullptr));
    rig.goal = Pose2{10.0, 0.0, 0.0};
    const auto at = [&rig](double x, double t, double theta) {
      rig.pose = Pose2{x, 0.0, theta};
      rig.time_s = t;
      return rig.Plan();
    };
    at(0.0, 0.0, 0.0);
    at(1.0, 1.0, 0.0);
    for (int k = 1; k <= 8; ++k) at(1.0, 1.0 + 3.0 * k, 0.0);
    at(2.0, 26.0, 0.0);
    WallAhead(&rig);
    at(3.0, 27.0, kPi);
    return EvasionVisitCosts(rig);
  };
  const std::vector<double> dwelt = visits(3.0);
  const std::vector<double> moved = visits(0.0);
  ASSERT_GE(dwelt.size(), 2u);
  ASSERT_EQ(dwelt.size(), moved.size());
  for (std::size_t k = 0; k < dwelt.size(); ++k) {
    EXPECT_NEAR(dwelt[k], 1.5, 1e-12);
    EXPECT_EQ(moved[k], 1.0);
  }
}

// Braking: a post 0.6 m ahead of the LiDAR (beams -2..2 deg) lies 0.95 m ahead of the axle
// at most, its nearest return in the body's straight band at x = 0.35 + 0.6 cos 2 deg =
// 0.949634 m; the front edge is at 0.65 and the margin 0.05, so the free straight sweep is
// 0.249634 m, and with brake_time 0.5 s the tracking speed is capped at 0.499269 m/s.
// Off (0), no cap.
TEST(DepBrake, TrackingSpeedIsCappedByTheFreeSweepAhead) {
  for (const double brake : {0.5, 0.0}) {
    Rig rig;
    ASSERT_TRUE(rig.Configure({{"brake_time", brake}}, nullptr));
    SetArc(&rig.scan, -2, 2, 0.6);
    const PlannerOutput out = rig.Plan();
    ASSERT_EQ(out.motion, Motion::kTrack) << rig.mode();
    if (brake == 0.0) {
      EXPECT_EQ(out.speed_cap_mps, std::numeric_limits<double>::infinity());
    } else {
      EXPECT_NEAR(out.speed_cap_mps, (0.6 * std::cos(Deg(2.0)) - 0.35) / 0.5, 1e-9);
    }
  }
}

// Stopping before a turn: no obstacle, goal straight behind (-5, 0): bearing pi > pi/2,
// a turn on the spot. Rolling forward at 0.1 m/s (odometry), stop_before_turn makes it a
// stop; at 0.01 m/s (under 0.02) or with the switch off, the turn.
TEST(DepStopBeforeTurn, ATurnOnTheSpotWaitsUntilTheRobotHasStopped) {
  for (const bool on : {true, false}) {
    for (const double v : {0.1, 0.01}) {
      Rig rig;
      ASSERT_TRUE(rig.Configure({{"stop_before_turn", on}}, nullptr));
      rig.goal = Pose2{-5.0, 0.0, 0.0};
      rig.velocity = Twist2{v, 0.0};
      const PlannerOutput out = rig.Plan();
      EXPECT_EQ(out.motion, on && v > 0.02 ? Motion::kStop : Motion::kRotateInPlace)
          << "on " << on << " v " << v;
    }
  }
}

// The rule is judged only before a turn starts. Goal behind as above: at 0.1 m/s a stop,
// at 0.01 m/s the turn; once turning, 0.1 m/s (odometry's noise while the wheels turn
// opposite ways) keeps the turn. A cycle of tracking (goal ahead, (5, 0), bearing 0) ends
// the turn, so the next turn at 0.1 m/s waits again.
TEST(DepStopBeforeTurn, ATurnUnderWayIsNotStoppedAgain) {
  Rig rig;
  ASSERT_TRUE(rig.Configure({}, nullptr));
  const Pose2 behind{-5.0, 0.0, 0.0};
  const Pose2 ahead{5.0, 0.0, 0.0};
  struct Cycle {
    Pose2 goal;
    double v;
    Motion expected;
  };
  const Cycle cycles[] = {{behind, 0.1, Motion::kStop},         {behind, 0.01, Motion::kRotateInPlace},
                          {behind, 0.1, Motion::kRotateInPlace}, {behind, 0.1, Motion::kRotateInPlace},
                          {ahead, 0.1, Motion::kTrack},          {behind, 0.1, Motion::kStop}};
  int k = 0;
  for (const Cycle& c : cycles) {
    rig.goal = c.goal;
    rig.velocity = Twist2{c.v, 0.0};
    EXPECT_EQ(rig.Plan().motion, c.expected) << "cycle " << k;
    ++k;
  }
}

// turn_keep_distance. A wall x = -1 in the LiDAR frame (beams 135..225 deg, world x = -0.65)
// hides the goal (-5, 0) behind the robot. Its edge (-0.65, -1) gives the evasion point
// P_R = (-0.65 + 0.75 / sqrt 2, -1 - 0.75 / sqrt 2) = (-0.119670, -1.530330), behind: cycle 1
// turns on the spot toward it. Then the robot faces P_R (same scan) with its axle 0, 0.5 and
// 0.6 m along the way: at 0 the turn has just ended and P_R is kept as the turn's target
// ("keep-turn") whatever the parameter; with 0.55 m it still is at 0.5 m, and at 0.6 m P_R
// stays only through commitment ("keep-target", a discount that a cheaper point could beat);
// with 0 (off) commitment takes over from the first cycle after the turn.
TEST(DepTurnKeep, TheTurnsTargetIsKeptForTurnKeepDistanceOfTravel) {
  const Vec2 p_r(-0.65 + 0.75 / std::sqrt(2.0), -1.0 - 0.75 / std::sqrt(2.0));
  for (const double keep : {0.55, 0.0}) {
    Rig rig;
    ASSERT_TRUE(rig.Configure({{"turn_keep_distance", keep}}, nullptr));
    rig.goal = Pose2{-5.0, 0.0, 0.0};
    SetWallX(&rig.scan, -1.0, 135, 225);
    const PlannerOutput first = rig.Plan();
    EXPECT_EQ(first.motion, Motion::kRotateInPlace);
    EXPECT_NEAR((first.target - p_r).norm(), 0.0, 1e-6);
    const double heading = std::atan2(p_r.y(), p_r.x());
    const double along[] = {0.0, 0.5, 0.6};
    const char* kept[] = {"keep-turn", "keep-turn", "keep-target"};
    const char* off[] = {"keep-turn", "keep-target", "keep-target"};
    for (int k = 0; k < 3; ++k) {
      rig.pose = Pose2{along[k] * std::cos(heading), along[k] * std::sin(heading), heading};
      const PlannerOutput out = rig.Plan();
      EXPECT_EQ(out.motion, Motion::kTrack) << k;
      EXPECT_EQ(rig.mode(), keep > 0.0 ? kept[k] : off[k]) << "keep " << keep << " cycle " << k;
      EXPECT_NEAR((out.target - p_r).norm(), 0.0, 1e-6) << k;
    }
  }
}

// First cycle: the wall ahead, goal (5, 0.5): DEP picks P_L = (0.819670, 1.530330) (see
// WallAheadChoosesTheEvasionPointNearerTheGoal, J = 1.682101). Second cycle, same pose: a
// narrow post 1.5 m straight ahead (beams -3..3) instead. P_L is no evasion point of this
// scan, but as the last target it stays a candidate, reachable with the body fitting at it
// (the post's nearest edge is 1.59 m off the line), at J - commit_bonus = 1.582101.
TEST(DepCommit, TheLastTargetStaysACandidateAtADiscount) {
  for (const double bonus : {0.1, 0.0}) {
    Rig rig;
    ASSERT_TRUE(rig.Configure({{"commit_bonus", bonus}}, nullptr));
    rig.goal = Pose2{5.0, 0.5, 0.0};
    WallAhead(&rig);
    const PlannerOutput first = rig.Plan();
    ASSERT_NEAR(first.target.x(), 0.8196699141100894, 1e-9);
    rig.scan = EmptyScan(360);
    SetArc(&rig.scan, -3, 3, 1.5);
    rig.Plan();
    int kept = -1;
    for (std::size_t k = 0; k < rig.diag().candidates.size(); ++k) {
      if ((rig.diag().candidates[k].point - first.target).norm() < 1e-12) kept = static_cast<int>(k);
    }
    if (bonus == 0.0) {
      EXPECT_EQ(kept, -1);
      continue;
    }
    ASSERT_GE(kept, 0);
    EXPECT_NEAR(rig.diag().candidates[static_cast<std::size_t>(kept)].cost,
                1.682101 - 0.1, 1e-6);
  }
}

// ---- Dead ends and backing out ----

// The ring at 1 m with a 20 deg hole behind (NoCandidateTurnsTowardTheWidestOpening): the
// turn toward the hole is blocked both ways, mode blocked-turn. With dead_end_weight > 0 the
// place is marked: the middle of the front edge, axle + front (cos theta, sin theta) =
// (0.65, 0) at the origin facing +x.
void HoleBehind(Rig* rig) {
  rig->scan = EmptyScan(360);
  SetArc(&rig->scan, -169, 169, 1.0);
}

// Second cycle, same pose: the wall ahead (goal (5, 0.5)). Every evasion point within
// dead_end_radius = 2 m of (0.65, 0) pays dead_end_weight = 2 more than with the marks off;
// the others pay nothing, and P_L itself, (0.819670, 1.530330), is 1.539 m from the mark.
TEST(DepDeadEnd, EvasionPointsInsideAMarkPayTheWeight) {
  const auto run = [](double weight) {
    Rig rig;
    EXPECT_TRUE(rig.Configure(
        {{"dead_end_weight", weight}, {"dead_end_radius", 2.0}, {"backout_distance", 0.0}}, nullptr));
    rig.goal = Pose2{5.0, 0.5, 0.0};
    HoleBehind(&rig);
    const PlannerOutput blocked = rig.Plan();
    EXPECT_EQ(rig.mode(), "blocked-turn");
    EXPECT_EQ(blocked.motion, Motion::kStop);  // backout_distance 0: marking only
    EXPECT_TRUE(blocked.no_admissible_motion);
    rig.scan = EmptyScan(360);
    WallAhead(&rig);
    rig.Plan();
    return rig.diag().candidates;
  };
  const std::vector<Candidate> on = run(2.0);
  const std::vector<Candidate> off = run(0.0);
  ASSERT_EQ(on.size(), off.size());
  int paying = 0;
  bool saw_p_left = false;
  for (std::size_t k = 0; k < on.size(); ++k) {
    ASSERT_EQ(on[k].point, off[k].point);
    const bool inside = (on[k].point - Vec2(0.65, 0.0)).norm() < 2.0 && !on[k].is_goal;
    EXPECT_NEAR(on[k].cost - off[k].cost, inside ? 2.0 : 0.0, 1e-12) << k;
    paying += inside ? 1 : 0;
    saw_p_left = saw_p_left || (on[k].point - Vec2(0.8196699141100894, 1.5303300858899107)).norm() < 1e-9;
  }
  EXPECT_GE(paying, 1);
  EXPECT_TRUE(saw_p_left);
}

// Blocked both ways with backout_distance 0.6: DEP reverses straight back at 0.1 m/s. The
// rear is free: beams 170..190 see nothing, and the nearest ring points in the band of
// half-width 0.4 + 0.05 behind the body are beams 154 and 206 (sin 26 deg = 0.438 < 0.45):
// robot frame x = 0.35 + cos 154 deg = -0.5488, 0.3488 m behind the inflated rear edge
// (-0.2), more than the 0.025 m of a 0.25 s look-ahead. At 0.3 m back it goes on; then
// with the hole closed at 0.5 m (robot x = -0.15, the rear edge itself) the rear is not free:
// it plans again, is blocked again (enclosed, every turn sweeps the ring) 0.3 m from the
// first mark (< half of dead_end_radius: the same dead end, hit twice) and, unable to back
// further, stops as without the parameter.
TEST(DepBackout, BlockedBothWaysItReversesWhileTheRearIsFree) {
  Rig rig;
  ASSERT_TRUE(rig.Configure({{"backout_distance", 0.6}, {"dead_end_weight", 1.0}}, nullptr));
  HoleBehind(&rig);
  PlannerOutput out = rig.Plan();
  EXPECT_EQ(rig.mode(), "back-out");
  EXPECT_EQ(out.motion, Motion::kVelocity);
  EXPECT_EQ(out.v_mps, -0.1);
  EXPECT_EQ(out.omega_radps, 0.0);
  EXPECT_FALSE(out.no_admissible_motion);
  rig.pose = Pose2{-0.3, 0.0, 0.0};
  out = rig.Plan();
  EXPECT_EQ(rig.mode(), "back-out");
  EXPECT_EQ(out.motion, Motion::kVelocity);
  SetArc(&rig.scan, 170, 190, 0.5);
  out = rig.Plan();
  EXPECT_EQ(rig.mode(), "blocked-turn");
  EXPECT_EQ(out.motion, Motion::kStop);
  EXPECT_TRUE(out.no_admissible_motion);
}

// Backing out ends 0.6 m from where the turn was blocked; the next cycle plans again.
TEST(DepBackout, BackingOutEndsAtTheDistance) {
  Rig rig;
  ASSERT_TRUE(rig.Configure({{"backout_distance", 0.6}}, nullptr));
  HoleBehind(&rig);
  rig.Plan();
  ASSERT_EQ(rig.mode(), "back-out");
  rig.pose = Pose2{-0.59, 0.0, 0.0};
  rig.Plan();
  EXPECT_EQ(rig.mode(), "back-out");
  rig.pose = Pose2{-0.6, 0.0, 0.0};
  rig.scan = EmptyScan(360);  // nothing in view: straight to the goal
  const PlannerOutput out = rig.Plan();
  EXPECT_EQ(rig.mode(), "goal");
  EXPECT_EQ(out.motion, Motion::kTrack);
}

// A dead end hit more than kMaxBackouts = 3 times is not backed out of again: a stop.
TEST(DepBackout, AtMostThreeBackoutsPerDeadEnd) {
  Rig rig;
  ASSERT_TRUE(rig.Configure({{"backout_distance", 0.6}}, nullptr));
  for (int attempt = 1; attempt <= 4; ++attempt) {
    rig.pose = Pose2{};
    HoleBehind(&rig);
    rig.Plan();
    EXPECT_EQ(rig.mode(), attempt <= 3 ? "back-out" : "blocked-turn") << attempt;
    rig.pose = Pose2{-0.6, 0.0, 0.0};  // backed out: the next cycle plans again
    rig.scan = EmptyScan(360);
    rig.Plan();
    EXPECT_EQ(rig.mode(), "goal") << attempt;
  }
}

// ---- Parameters ----

double D(const ParamMap& p, const char* name) { return std::get<double>(p.at(name)); }

TEST(DepParams, DefaultsAreThePapersAndEveryNameIsExposed) {
  Rig rig;
  const ParamMap p = rig.Parameters();
  EXPECT_EQ(p.size(), 31u);
  EXPECT_EQ(D(p, "turn_keep_distance"), 0.55);
  EXPECT_EQ(D(p, "eps_floor"), 0.1);
  EXPECT_EQ(D(p, "dead_end_weight"), 2.0);
  EXPECT_EQ(D(p, "dead_end_radius"), 1.0);
  EXPECT_EQ(D(p, "backout_distance"), 0.6);
  EXPECT_EQ(D(p, "progress_slack"), 4.0);
  EXPECT_EQ(D(p, "backout_speed"), 0.1);
  EXPECT_EQ(std::get<bool>(p.at("turn_free_way")), false);
  EXPECT_EQ(std::get<bool>(p.at("half_plane_gaps")), true);
  EXPECT_EQ(std::get<bool>(p.at("keep_last")), true);
  EXPECT_EQ(std::get<bool>(p.at("fallback_turn")), true);
  EXPECT_EQ(std::get<bool>(p.at("gap_middle")), true);
  EXPECT_EQ(std::get<bool>(p.at("goal_line_of_sight")), true);
  EXPECT_EQ(D(p, "commit_bonus"), 0.1);
  EXPECT_EQ(D(p, "commit_radius"), 0.3);
  EXPECT_EQ(D(p, "visit_weight"), 1.0);
  EXPECT_EQ(D(p, "visit_radius"), 1.5);
  EXPECT_EQ(D(p, "visit_cap"), 3.0);
  EXPECT_EQ(D(p, "dwell_time"), 3.0);
  EXPECT_EQ(D(p, "brake_time"), 0.5);
  EXPECT_EQ(std::get<bool>(p.at("stop_before_turn")), true);
  EXPECT_EQ(D(p, "reach_margin"), 0.1);
  EXPECT_EQ(D(p, "reach_max_scale"), 2.0);
  EXPECT_EQ(D(p, "d_max"), 2.0);
  EXPECT_EQ(D(p, "eps"), 0.35);
  EXPECT_EQ(D(p, "w_dist"), 1.0);
  EXPECT_EQ(D(p, "w_angle"), 0.5);
  EXPECT_NEAR(D(p, "delta_max"), Deg(3.0), 1e-15);
  EXPECT_NEAR(D(p, "rotate_in_place_angle"), kPi / 2.0, 1e-15);
  EXPECT_EQ(D(p, "goal_reached_radius"), 0.15);
  EXPECT_EQ(D(p, "align_angle"), 0.2);
  EXPECT_TRUE(DepConfig{}.Validate(nullptr));
  // The paper's four numbers are marked as the paper's; every other default is ours.
  int paper = 0;
  for (const Field<DepConfig>& f : DepFields()) paper += f.info.source == FieldSource::kPaper;
  EXPECT_EQ(paper, 4);
}

TEST(DepParams, UnknownNameIsRejectedWithASuggestion) {
  Rig rig;
  std::string error;
  EXPECT_FALSE(rig.Configure({{"w_angel", 0.3}}, &error));
  EXPECT_NE(error.find("unknown parameter 'w_angel'"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean 'w_angle'"), std::string::npos) << error;
  EXPECT_EQ(D(rig.Parameters(), "w_angle"), 0.5);
}

TEST(DepParams, InvalidValueIsRejectedAndThePlannerIsUnchanged) {
  Rig rig;
  WallAhead(&rig);
  rig.goal = Pose2{5.0, 0.5, 0.0};
  ASSERT_TRUE(rig.Configure({{"eps", 0.2}}, nullptr));
  const PlannerOutput before = rig.Plan();
  const ParamMap params_before = rig.Parameters();
  std::string error;
  EXPECT_FALSE(rig.Configure({{"d_max", -1.0}}, &error));
  EXPECT_EQ(error, "d_max: must be a number in [0.1, 12] m, got -1");
  EXPECT_FALSE(rig.Configure({{"eps", 0.3}, {"w_dist", 0.0}, {"w_angle", 0.0}}, &error));
  EXPECT_EQ(error, "w_angle: must be > 0 when w_dist is 0 (both 0 leaves no cost)");
  EXPECT_FALSE(rig.Configure({{"delta_max", 2.0}}, &error));
  EXPECT_EQ(error, "delta_max: must be a number in [0, 1.5707963267948966] rad, got 2");
  EXPECT_FALSE(rig.Configure({{"gap_middle", 1.0}}, &error));  // a bool, not a number
  EXPECT_EQ(error, "gap_middle: must be true or false, got 1");
  EXPECT_EQ(rig.Parameters(), params_before);
  EXPECT_EQ(D(rig.Parameters(), "eps"), 0.2);
  EXPECT_EQ(rig.Plan().target, before.target);
}

TEST(DepParams, AWholeNumberIsAcceptedWhereADistanceIsExpected) {
  Rig rig;
  ASSERT_TRUE(rig.Configure({{"d_max", std::int64_t{3}}}, nullptr));
  EXPECT_EQ(D(rig.Parameters(), "d_max"), 3.0);
}

TEST(DepParams, EachFieldIsValidated) {
  const struct {
    const char* name;
    double bad;
  } cases[] = {{"d_max", 0.0},
               {"eps", -0.1},
               {"w_dist", -1.0},
               {"w_angle", std::numeric_limits<double>::quiet_NaN()},
               {"delta_max", -0.01},
               {"rotate_in_place_angle", 0.0},
               {"goal_reached_radius", -1.0},
               {"align_angle", 1.6}};  // > rotate_in_place_angle = pi/2
  for (const auto& c : cases) {
    DepConfig cfg;
    for (const Field<DepConfig>& f : DepFields()) {
      if (f.info.name == std::string(c.name)) f.set(cfg, c.bad);  // bypasses CheckValue
    }
    std::string error;
    EXPECT_FALSE(cfg.Validate(&error)) << c.name;
    EXPECT_EQ(error.rfind(c.name, 0), 0u) << error;  // the message starts with the field
  }
}

// ---- State ----

struct Trace {
  std::vector<double> numbers;  // target, motion, chosen direction per cycle
  std::vector<std::string> modes;
};

// Ring 1.95 (no candidate: its mode depends on what came before), wall (evasion), ring 1.95
// again (keep-turn: the wall cycle's target needed a turn on the spot, and it stays
// reachable inside the ring, so the turn is finished toward it), then a ring with a hole behind from another pose (its turn is blocked both ways: it backs out).
Trace RunSequence(Rig* rig) {
  Trace t;
  auto cycle = [&](const Pose2& pose) {
    rig->pose = pose;
    const PlannerOutput o = rig->Plan();
    t.numbers.insert(t.numbers.end(), {o.target.x(), o.target.y(),
                                       static_cast<double>(o.motion),
                                       rig->diag().chosen_direction});
    t.modes.emplace_back(rig->diag().mode);
  };
  rig->scan = EmptyScan(360);
  SetArc(&rig->scan, 0, 359, 1.95);
  cycle(Pose2{});
  rig->scan = EmptyScan(360);
  WallAhead(rig);
  cycle(Pose2{});
  rig->scan = EmptyScan(360);
  SetArc(&rig->scan, 0, 359, 1.95);
  cycle(Pose2{});
  rig->scan = EmptyScan(360);
  SetArc(&rig->scan, -169, 169, 1.0);
  cycle(Pose2{0.2, 0.1, 0.3});
  return t;
}

TEST(DepState, ResetGivesIdenticalReruns) {
  Rig rig;
  rig.goal = Pose2{5.0, 0.5, 0.0};
  const Trace first = RunSequence(&rig);
  EXPECT_EQ(first.modes,
            (std::vector<std::string>{"enclosed", "evasion", "keep-turn", "back-out"}));
  rig.planner->Reset();
  const Trace second = RunSequence(&rig);
  ASSERT_EQ(first.numbers.size(), second.numbers.size());
  EXPECT_EQ(std::memcmp(first.numbers.data(), second.numbers.data(),
                        first.numbers.size() * sizeof(double)),
            0);
  EXPECT_EQ(first.modes, second.modes);
  // Without Reset the planner is still backing out of the hole cycle's dead end: the axle at
  // the origin is hypot(0.2, 0.1) = 0.224 m from where it was blocked, under backout_distance
  // 0.6, and the 1.95 m ring leaves the rear free; after Reset it was "enclosed".
  const Trace third = RunSequence(&rig);
  EXPECT_EQ(third.modes[0], "back-out");
}

TEST(DepState, DiagnosticsDoNotReallocateOnceWarm) {
  Rig rig;
  Posts(&rig, 1.51);
  rig.Plan();
  const Diagnostics& d = rig.planner->diagnostics();
  const Vec2* cand = d.FindPoints("candidates")->points.data();
  const double* values = d.FindPoints("candidates")->values.data();
  const Vec2* left = d.FindPoints("evasion_left")->points.data();
  for (double r : {1.49, 1.6, 1.51}) {
    rig.scan = EmptyScan(360);
    Posts(&rig, r);
    rig.Plan();
    EXPECT_EQ(d.FindPoints("candidates")->points.data(), cand);
    EXPECT_EQ(d.FindPoints("candidates")->values.data(), values);
    EXPECT_EQ(d.FindPoints("evasion_left")->points.data(), left);
  }
}

// ---- Degenerate input ----

void ExpectFinite(Rig* rig, const char* what) {
  const PlannerOutput out = rig->Plan();
  EXPECT_TRUE(IsFinite(out.target)) << what;
  EXPECT_TRUE(std::isfinite(rig->diag().chosen_direction)) << what;
  for (const Candidate& c : rig->diag().candidates) {
    EXPECT_TRUE(IsFinite(c.point) && std::isfinite(c.cost)) << what;
  }
  for (const Vec2& p : rig->diag().evasion_left) EXPECT_TRUE(IsFinite(p)) << what;
  for (const Vec2& p : rig->diag().evasion_right) EXPECT_TRUE(IsFinite(p)) << what;
  EXPECT_NE(std::string(rig->diag().mode), "") << what;
}

TEST(DepDegenerate, EveryScanGivesFiniteOutput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Rig rig;
  rig.scan = Scan{};
  ExpectFinite(&rig, "empty scan");
  EXPECT_EQ(rig.mode(), "goal");
  for (const double v : {kNoReturn, 0.15, nan, inf, -1.0, 0.5, 2.0, 1e300}) {
    rig.scan = EmptyScan(360);
    rig.scan.ranges.assign(360, v);
    ExpectFinite(&rig, "uniform scan");
  }
  for (const int n : {1, 2, 3, 7}) {
    rig.scan = EmptyScan(n);
    rig.scan.ranges.assign(static_cast<std::size_t>(n), 1.0);
    ExpectFinite(&rig, "tiny scan");
    rig.scan.ranges[0] = kNoReturn;
    ExpectFinite(&rig, "tiny scan with a hole");
  }
  rig.scan = EmptyScan(360);
  for (int i = 0; i < 360; i += 2) rig.scan.ranges[static_cast<std::size_t>(i)] = 0.5;
  ExpectFinite(&rig, "every other beam");
  rig.scan.angles.clear();  // angles are not read
  ExpectFinite(&rig, "no angles");
}

TEST(DepDegenerate, GoalOnTheRobotOrTheLidar) {
  Rig rig;
  WallAhead(&rig);
  rig.goal = Pose2{0.0, 0.0, 0.0};
  ExpectFinite(&rig, "goal at the axle");
  rig.goal = Pose2{0.35, 0.0, 0.0};  // on the LiDAR: corridor of length 0
  ExpectFinite(&rig, "goal at the LiDAR");
  EXPECT_TRUE(rig.diag().goal_visible);
}

TEST(DepDegenerate, BrokenPoseOrGeometryStopsAndSaysSo) {
  Rig rig;
  WallAhead(&rig);
  rig.pose = Pose2{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
  PlannerOutput out = rig.Plan();
  EXPECT_TRUE(IsFinite(out.target));
  EXPECT_EQ(out.motion, Motion::kStop);
  EXPECT_EQ(rig.mode(), "invalid-input");
  rig.pose = Pose2{};
  rig.robot.width = -1.0;
  out = rig.Plan();
  EXPECT_EQ(out.motion, Motion::kStop);
  rig.robot = RobotGeometry{};
  rig.pose = Pose2{0.0, 0.0, 1e9};  // a huge heading is still an angle
  ExpectFinite(&rig, "huge heading");
}

}  // namespace
}  // namespace depbench::planners
