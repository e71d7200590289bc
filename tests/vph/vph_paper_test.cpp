// `vph_paper` and the switches that make it (docs/vph.md, "vph_paper"): the front semicircle,
// the threshold and literal clipping, the linear speed law, no turning on the spot, no goal
// shortcut. Every expected value is worked out by hand in the comment above it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "planners/registry.h"
#include "planners/vph/vph.h"
#include "planners/vph/vph_steps.h"
#include "tests/vph/vph_test_util.h"

namespace depbench::planners::vph {
namespace {

using namespace vph_test;  // the scans, the rig and the constants of these tests

// The planner's step 1 for a front semicircle: ranges behind are nothing (+inf) before the
// enlargement, the histogram behind is -R after it.
std::vector<double> SemicircleHistogram(const Scan& scan, double radius, double yaw) {
  const int n = static_cast<int>(scan.size());
  std::vector<double> ranges, sines, hist;
  SanitizeRanges(scan, &ranges);
  BuildSineTable(n, &sines);
  MaskBehind(n, yaw, kInf, &ranges);
  EnlargeHistogram(ranges, radius, sines, &hist);
  MaskBehind(n, yaw, -radius, &hist);
  return hist;
}

// ---- The front semicircle ----

TEST(VphSemicircle, FrontHalfIsWithinAQuarterTurnOfTheHeadingBoundaryIncluded) {
  // 36 beams of 10 deg, LiDAR along the heading: beams 0..9 (0..90 deg) and 27..35
  // (-90..-10 deg) are in front, 19 beams; 10..26 (100..260 deg) are behind.
  int front = 0;
  for (int i = 0; i < 36; ++i) front += InFrontHalf(i, 36, 0.0) ? 1 : 0;
  EXPECT_EQ(front, 19);
  EXPECT_TRUE(InFrontHalf(0, 36, 0.0));
  EXPECT_TRUE(InFrontHalf(9, 36, 0.0));    // +90 deg: the boundary counts
  EXPECT_TRUE(InFrontHalf(27, 36, 0.0));   // -90 deg
  EXPECT_FALSE(InFrontHalf(10, 36, 0.0));  // 100 deg
  EXPECT_FALSE(InFrontHalf(18, 36, 0.0));  // 180 deg
  EXPECT_FALSE(InFrontHalf(26, 36, 0.0));  // 260 deg = -100 deg
  // LiDAR yawed +90 deg: beam i looks at i * 10 + 90 deg in the robot frame, so beam 0
  // (robot 90 deg) is in, beam 1 (100 deg) out, beam 27 (robot 360 = 0 deg) in, beam 18
  // (robot 270 = -90 deg) in, beam 17 (-100 deg) out.
  EXPECT_TRUE(InFrontHalf(0, 36, kPi / 2.0));
  EXPECT_FALSE(InFrontHalf(1, 36, kPi / 2.0));
  EXPECT_TRUE(InFrontHalf(27, 36, kPi / 2.0));
  EXPECT_TRUE(InFrontHalf(18, 36, kPi / 2.0));
  EXPECT_FALSE(InFrontHalf(17, 36, kPi / 2.0));
}

TEST(VphSemicircle, ObstaclesBehindBlockNothingAndNothingBehindIsFree) {
  // 36 beams, R = 0.5. Beam 18 (180 deg) sees a post at 1.0 m: with a full circle it blocks
  // asin(0.5 / 1.0) = 30 deg = 3 beams either side (15..21) at 1.0 - 0.5 = 0.5 m.
  // Beam 8 (80 deg) sees a post at 1.0 m: it blocks beams 5..11 at 0.5 m; 10 and 11 are
  // behind, so with a semicircle only 5..9 keep 0.5. Everything else: 12 - 0.5 = 11.5 m
  // in front, -0.5 m behind.
  Scan scan = UniformScan(36);
  scan.ranges[18] = 1.0;
  scan.ranges[8] = 1.0;
  const std::vector<double> h = SemicircleHistogram(scan, 0.5, 0.0);
  ASSERT_EQ(h.size(), 36u);
  for (int k = 0; k <= 4; ++k) EXPECT_DOUBLE_EQ(h[k], 11.5) << k;
  for (int k = 5; k <= 9; ++k) EXPECT_DOUBLE_EQ(h[k], 0.5) << k;
  for (int k = 10; k <= 26; ++k) EXPECT_DOUBLE_EQ(h[k], -0.5) << k;
  for (int k = 27; k <= 35; ++k) EXPECT_DOUBLE_EQ(h[k], 11.5) << k;
  // D_f = 1.5: the one valley is beams 27..4 (wrapping), 9 + 5 = 14 beams = 140 deg; the
  // walk starts after the lowest blocked beam (5) and meets it at 27.
  std::vector<Valley> v;
  FindValleys(h, 1.5, &v);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], Valley(27, 4));
  EXPECT_EQ(ValleyLength(v[0], 36), 14);
}

TEST(VphSemicircle, AnEmptyFieldIsOneValleyOfHalfACircle) {
  // Nothing in sight: the front 19 beams (27..9) are free at 11.5 >= D_f, the 17 behind
  // are not (-0.5 < 1.5): one valley of 19 beams = 190 deg, from -90 to +90 deg.
  const std::vector<double> h = SemicircleHistogram(UniformScan(36), 0.5, 0.0);
  std::vector<Valley> v, kept;
  FindValleys(h, 1.5, &v);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], Valley(27, 9));
  EXPECT_EQ(ValleyLength(v[0], 36), 19);
  KeepWideValleys(v, 36, 10.0 * kDeg, &kept);
  EXPECT_EQ(kept, v);
  // Its edges are the field of view's: the edge beams see 12 m, so each side clips
  // asin((0.5 + 1.5) / 12) = 9.59 deg -> ceil(0.959) = 1 beam: 28..8.
  std::vector<double> r;
  SanitizeRanges(UniformScan(36), &r);
  Valley c;
  ASSERT_TRUE(ClipValley(v[0], r, 0.5, 1.5, 0.0, false, &c));
  EXPECT_EQ(c, Valley(28, 8));
}

// ---- Threshold and the literal clipping ----

TEST(VphPaperClip, AValleyThatClipsToNothingIsDroppedWhenTheCentreIsNotKept) {
  std::vector<double> r(360, 4.0);  // asin(2 / 4) = 30 deg -> 30 beams per side
  Valley c{-1, -1};
  // 100..110 is 11 beams < 60: nothing is left; literal clipping drops it, ours keeps 105.
  EXPECT_FALSE(ClipValley({100, 110}, r, 0.5, 1.5, 0.0, false, &c));
  EXPECT_EQ(c, Valley(-1, -1));  // untouched
  ASSERT_TRUE(ClipValley({100, 110}, r, 0.5, 1.5, 0.0, true, &c));
  EXPECT_EQ(c, Valley(105, 105));
  // 100..160 is 61 beams: 30 off each side leaves exactly beam 130, kept either way.
  ASSERT_TRUE(ClipValley({100, 160}, r, 0.5, 1.5, 0.0, false, &c));
  EXPECT_EQ(c, Valley(130, 130));
  // 100..159 is 60 beams: 30 + 30 = 60 >= 60, nothing left.
  EXPECT_FALSE(ClipValley({100, 159}, r, 0.5, 1.5, 0.0, false, &c));
}

// The Sec. 4.2 corridor's width (1.8 m: walls 0.9 m either side of the LiDAR) at D_f = 1.5 m,
// 1 deg beams, R = 0.5. A wall point at bearing psi is at d = 0.9 / sin(psi) and blocks
// (d - 0.5 < 1.5) when d < 2, i.e. psi > asin(0.45) = 26.74 deg; its window reaches down to
// psi - asin(0.5 sin(psi) / 0.9). psi = 27: d = 1.9824, asin(0.25222) = 14.609 -> 12.391 deg;
// psi = 28: asin(0.26082) = 15.119 -> 12.881; higher psi reach less far. So beams 13..27 are
// blocked and 12 is free: the valley ahead is -12..12, 25 beams = 25 deg >= W_max = 10 deg.
// Its edge beams see the wall at 0.9 / sin(12 deg) = 4.3288 m; asin(2.0 / 4.3288) = 27.52
// deg -> 28 beams a side, 56 > 25: the literal clipping leaves no direction ahead.
TEST(VphPaperClip, TheCorridorOfSec42HasAValleyThatTheLiteralClipEmpties) {
  Scan scan = UniformScan(360);
  for (int i = 0; i < 360; ++i) {
    const double s = std::abs(std::sin(i * kDeg));
    if (s > 1e-12) scan.ranges[i] = std::min(12.0, 0.9 / s);
  }
  const std::vector<double> h = SemicircleHistogram(scan, 0.5, 0.0);
  std::vector<Valley> v, kept;
  FindValleys(h, 1.5, &v);
  KeepWideValleys(v, 360, 10.0 * kDeg, &kept);
  ASSERT_EQ(kept.size(), 1u);  // behind is not seen: only the valley ahead
  EXPECT_EQ(kept[0], Valley(348, 12));
  EXPECT_EQ(ValleyLength(kept[0], 360), 25);
  std::vector<double> r;
  SanitizeRanges(scan, &r);
  EXPECT_NEAR(ClipAngle(r[12], 0.5, 1.5, 0.0) / kDeg, 27.52, 0.01);
  EXPECT_EQ(ClipBeams(ClipAngle(r[12], 0.5, 1.5, 0.0), 360), 28);
  Valley c;
  EXPECT_FALSE(ClipValley(kept[0], r, 0.5, 1.5, 0.0, false, &c));
  // A fixed 5 deg clip leaves 348 + 5 = 353 .. 12 - 5 = 7, 15 beams.
  ASSERT_TRUE(ClipValley(kept[0], r, 0.5, 1.5, 5.0 * kDeg, false, &c));
  EXPECT_EQ(c, Valley(353, 7));
}

// ---- The linear speed law ----

TEST(VphPaperSpeed, LinearInTheFreeDistanceAheadUpToTheThreshold) {
  // v_max * min(1, D_ahead / D_f): 0.225 * 0.6 / 1.5 = 0.09 m/s.
  EXPECT_NEAR(SpeedLinear(0.225, 0.6, 1.5), 0.09, 1e-15);
  // At and above D_f: full speed.
  EXPECT_DOUBLE_EQ(SpeedLinear(0.225, 1.5, 1.5), 0.225);
  EXPECT_DOUBLE_EQ(SpeedLinear(0.225, 11.5, 1.5), 0.225);
  // The enlarged disc touching (D = 0) or overlapping (D < 0): stand still; NaN too.
  EXPECT_DOUBLE_EQ(SpeedLinear(0.225, 0.0, 1.5), 0.0);
  EXPECT_DOUBLE_EQ(SpeedLinear(0.225, -0.2, 1.5), 0.0);
  EXPECT_DOUBLE_EQ(SpeedLinear(0.225, kNaN, 1.5), 0.0);
  // D_f = 0: every direction with room is free, full speed with any room ahead.
  EXPECT_DOUBLE_EQ(SpeedLinear(0.225, 0.01, 0.0), 0.225);
  // Against the braking law at the same front distance 0.6 m: sqrt(2 * 0.05 * 0.6) = 0.245
  // > 0.225, so the braking law has not begun to slow where the linear one is at 40 %.
  EXPECT_DOUBLE_EQ(SpeedCap(0.225, 0.05, 0.6), 0.225);
}

// ---- The label ----

double D(const ParamMap& p, const char* name) { return std::get<double>(p.at(name)); }
bool B(const ParamMap& p, const char* name) { return std::get<bool>(p.at(name)); }
std::string S(const ParamMap& p, const char* name) { return std::get<std::string>(p.at(name)); }

TEST(VphPaperLabel, IsTheDefaultsWithEveryAdditionSwitchedOff) {
  const ParamMap paper = VphRig("vph_paper").Parameters();
  const ParamMap tuned = VphRig("vph").Parameters();
  ASSERT_EQ(paper.size(), tuned.size());
  EXPECT_EQ(S(tuned, "field_of_view"), "circle");
  EXPECT_EQ(S(paper, "field_of_view"), "semicircle");
  EXPECT_EQ(D(paper, "d_f"), 1.5);
  EXPECT_TRUE(B(paper, "clip"));
  EXPECT_FALSE(B(paper, "clip_keep_centre"));
  EXPECT_FALSE(B(paper, "turn_on_spot"));
  EXPECT_FALSE(B(paper, "goal_in_reach"));
  EXPECT_EQ(S(paper, "speed_law"), "linear");
  EXPECT_TRUE(B(tuned, "clip_keep_centre"));
  EXPECT_TRUE(B(tuned, "turn_on_spot"));
  EXPECT_TRUE(B(tuned, "goal_in_reach"));
  EXPECT_EQ(S(tuned, "speed_law"), "brake");
  // Every other field is the tuned default: a parameter set, not a second planner.
  int differing = 0;
  for (const auto& [name, value] : paper) differing += (tuned.at(name) != value) ? 1 : 0;
  EXPECT_EQ(differing, 6);
  std::string error;
  EXPECT_TRUE(VphPaperConfig().Validate(&error)) << error;
}

// Robot at the origin heading +x, LiDAR 0.35 m ahead, goal at (-5, -0.5): behind, a little right.
// With the defaults the chosen direction (the free beam nearest the goal) lies behind and
// the robot turns on the spot; vph_paper sees no direction behind (semicircle) and never
// turns on the spot: it tracks the front beam nearest the goal bearing.
TEST(VphPaperLabel, GoalBehindIsTrackedNotTurnedToward) {
  const Scan scan = UniformScan(360);
  const Pose2 pose{0.0, 0.0, 0.0};
  const Pose2 goal{-5.0, -0.5, 0.0};
  RobotGeometry robot;
  const Twist2 velocity;
  const DriveLimits limits;
  const PlannerInput in{scan, pose, goal, robot, 0.0, velocity, limits};
  VphRig tuned("vph");
  EXPECT_EQ(tuned.Plan(in).motion, Motion::kRotateInPlace);  // goal in reach, behind
  VphRig paper("vph_paper");
  const PlannerOutput out = paper.Plan(in);
  const vph_test::VphView d = paper.diagnostics();
  EXPECT_EQ(d.mode, "valley");  // no goal shortcut
  EXPECT_EQ(out.motion, Motion::kTrack);
  EXPECT_FALSE(out.target_is_goal);
  // Goal bearing from the LiDAR: atan2(-0.5, -5.35) = -174.66 deg. The valley is the front
  // half 270..90; its edges see 12 m, so asin(2 / 12) = 9.59 deg -> 10 beams off each side:
  // 280..80. Cost (deg) on the right, t in [-80, 0]: -t + 1.2 (t + 174.66) = 0.2 t + 209.6,
  // least at t = -80: 193.6; on the left, t = 80: 80 + 1.2 * 105.34 = 206.4. So -80 deg.
  EXPECT_NEAR(d.chosen_direction, -80.0 * kDeg, 1e-12);
  ASSERT_EQ(d.valleys_clipped.size(), 1u);
  EXPECT_EQ(d.valleys_clipped[0], std::make_pair(280, 80));
  // The linear law, open field: D_ahead = 11.5 >= D_f -> v_max.
  EXPECT_DOUBLE_EQ(out.speed_cap_mps, 0.225);
}

}  // namespace
}  // namespace depbench::planners::vph
