// Each VPH step on small synthetic scans, against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "planners/vph/vph_steps.h"
#include "tests/vph/vph_test_util.h"

namespace depbench::planners::vph {
namespace {

using namespace vph_test;  // the scans, the rig and the constants of these tests

std::vector<double> Sines(int n) {
  std::vector<double> s;
  BuildSineTable(n, &s);
  return s;
}

std::vector<double> Enlarged(const Scan& scan, double radius) {
  std::vector<double> ranges, hist;
  SanitizeRanges(scan, &ranges);
  EnlargeHistogram(ranges, radius, Sines(static_cast<int>(scan.size())), &hist);
  return hist;
}

// ---- Step 0: the ranges the histogram uses ----

TEST(VphSanitize, NoReturnAndBadValuesAreFreeAtRangeMax) {
  Scan scan = UniformScan(7);
  scan.ranges = {kNoReturn, kNaN, kInf, -1.0, 20.0, 0.1, 3.0};
  std::vector<double> out;
  SanitizeRanges(scan, &out);
  // 0, NaN, inf, -1 -> range_max 12; 20 > 12 -> 12; 0.1 < range_min is kept (caution); 3 kept.
  EXPECT_EQ(out, (std::vector<double>{12.0, 12.0, 12.0, 12.0, 12.0, 0.1, 3.0}));
  scan.range_max = kNaN;  // unusable limit -> the RPLIDAR-A1's 12 m
  scan.ranges = {0.0, 15.0};
  SanitizeRanges(scan, &out);
  EXPECT_EQ(out, (std::vector<double>{12.0, 12.0}));
}

// ---- Step 1: enlargement ----

TEST(VphEnlarge, HalfWidthIsAsinOfRadiusOverRange) {
  const std::vector<double> s = Sines(360);  // 1 deg per beam, offsets 0..90
  ASSERT_EQ(s.size(), 91u);
  // asin(0.5 / 1.0) = 30 deg exactly: the beam at 30 deg is inside (boundary counts).
  EXPECT_EQ(BlockedHalfWidth(1.0, 0.5, s), 30);
  // asin(0.5 / 2.0) = 14.48 deg -> 14 beams.
  EXPECT_EQ(BlockedHalfWidth(2.0, 0.5, s), 14);
  // asin(0.5 / 12) = 2.39 deg -> 2 beams.
  EXPECT_EQ(BlockedHalfWidth(12.0, 0.5, s), 2);
  // asin(0.5 / 0.6) = 56.44 deg -> 56 beams.
  EXPECT_EQ(BlockedHalfWidth(0.6, 0.5, s), 56);
  // d <= R: clamped to pi/2 = 90 beams.
  EXPECT_EQ(BlockedHalfWidth(0.5, 0.5, s), 90);
  EXPECT_EQ(BlockedHalfWidth(0.3, 0.5, s), 90);
  // 36 beams (10 deg): asin(0.5) = 30 deg = 3 beams exactly; asin(0.25) = 14.5 deg -> 1.
  const std::vector<double> s36 = Sines(36);
  EXPECT_EQ(BlockedHalfWidth(1.0, 0.5, s36), 3);
  EXPECT_EQ(BlockedHalfWidth(2.0, 0.5, s36), 1);
}

TEST(VphEnlarge, SingleBeamBlocksExactlyItsWindow) {
  Scan scan = UniformScan(360);
  scan.ranges[100] = 1.0;  // D = 1.0 - 0.5 = 0.5 over beams 100 +/- 30
  const std::vector<double> h = Enlarged(scan, 0.5);
  for (int k = 70; k <= 130; ++k) EXPECT_DOUBLE_EQ(h[k], 0.5) << "beam " << k;
  // Just outside: the open beams' own 12 - 0.5 = 11.5.
  EXPECT_DOUBLE_EQ(h[69], 11.5);
  EXPECT_DOUBLE_EQ(h[131], 11.5);
  EXPECT_DOUBLE_EQ(h[0], 11.5);
}

TEST(VphEnlarge, WindowWrapsAcrossBeamZero) {
  Scan scan = UniformScan(360);
  scan.ranges[2] = 2.0;  // D = 1.5 over beams 2 +/- 14 = 348..359 and 0..16
  const std::vector<double> h = Enlarged(scan, 0.5);
  for (int k = 348; k <= 359; ++k) EXPECT_DOUBLE_EQ(h[k], 1.5) << "beam " << k;
  for (int k = 0; k <= 16; ++k) EXPECT_DOUBLE_EQ(h[k], 1.5) << "beam " << k;
  EXPECT_DOUBLE_EQ(h[347], 11.5);
  EXPECT_DOUBLE_EQ(h[17], 11.5);
}

TEST(VphEnlarge, NearerObstacleWinsWhereWindowsOverlap) {
  Scan scan = UniformScan(360);
  scan.ranges[10] = 1.0;  // D = 0.5 over 10 +/- 30 = 340..40
  scan.ranges[30] = 0.6;  // D = 0.1 over 30 +/- 56 = 334..86 (covers the first window)
  const std::vector<double> h = Enlarged(scan, 0.5);
  for (int k = 334; k <= 359; ++k) EXPECT_NEAR(h[k], 0.1, 1e-12) << "beam " << k;
  for (int k = 0; k <= 86; ++k) EXPECT_NEAR(h[k], 0.1, 1e-12) << "beam " << k;
  EXPECT_DOUBLE_EQ(h[333], 11.5);
  EXPECT_DOUBLE_EQ(h[87], 11.5);
}

TEST(VphEnlarge, ObstacleInsideTheDiscBlocksAHalfPlane) {
  Scan scan = UniformScan(360);
  scan.ranges[0] = 0.3;  // d <= R: D = 0.3 - 0.5 = -0.2 over 0 +/- 90
  const std::vector<double> h = Enlarged(scan, 0.5);
  EXPECT_NEAR(h[90], -0.2, 1e-12);
  EXPECT_NEAR(h[270], -0.2, 1e-12);
  EXPECT_DOUBLE_EQ(h[91], 11.5);
  EXPECT_DOUBLE_EQ(h[269], 11.5);
}

TEST(VphEnlarge, ThirtySixBeams) {
  Scan scan = UniformScan(36);
  scan.ranges[9] = 1.0;  // 90 deg; D = 0.5 over 9 +/- 3 (30 deg / 10 deg per beam)
  const std::vector<double> h = Enlarged(scan, 0.5);
  for (int k = 6; k <= 12; ++k) EXPECT_DOUBLE_EQ(h[k], 0.5) << "beam " << k;
  EXPECT_DOUBLE_EQ(h[5], 11.5);
  EXPECT_DOUBLE_EQ(h[13], 11.5);
}

// ---- Step 2: threshold ----

TEST(VphThreshold, FreeAtOrAboveTheSafetyDistance) {
  EXPECT_TRUE(IsFree(1.5, 1.5));
  EXPECT_FALSE(IsFree(1.4999, 1.5));
  // D_f = 1.5 + 2.0 s * 0.25 m/s = 2.0 m.
  EXPECT_DOUBLE_EQ(SafetyDistance(1.5, 2.0, 0.25), 2.0);
  // Unknown or negative speeds add nothing.
  EXPECT_DOUBLE_EQ(SafetyDistance(1.5, 2.0, kNaN), 1.5);
  EXPECT_DOUBLE_EQ(SafetyDistance(1.5, 2.0, -1.0), 1.5);
}

// ---- Step 3: valleys and the minimum width ----

std::vector<double> Histogram36(std::initializer_list<std::pair<int, int>> free_runs) {
  std::vector<double> h(36, 0.0);  // blocked (0 < D_f = 1)
  for (const auto& [a, b] : free_runs)
    for (int k = a; k <= b; ++k) h[k] = 2.0;
  return h;
}

TEST(VphValleys, MaximalRunsWrappingAcrossBeamZero) {
  // Free: 0..3, 10..14, 30..35. 30..35 and 0..3 are one valley across beam 0.
  const std::vector<double> h = Histogram36({{0, 3}, {10, 14}, {30, 35}});
  std::vector<Valley> v;
  FindValleys(h, 1.0, &v);
  // Walk starts after the lowest blocked beam (4): 10..14 first, the wrapping one last.
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], Valley(10, 14));
  EXPECT_EQ(v[1], Valley(30, 3));
  EXPECT_EQ(ValleyLength(v[0], 36), 5);
  EXPECT_EQ(ValleyLength(v[1], 36), 10);  // 6 beams (30..35) + 4 beams (0..3)
}

TEST(VphValleys, AllFreeAndNoneFree) {
  std::vector<Valley> v;
  FindValleys(std::vector<double>(36, 2.0), 1.0, &v);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], Valley(0, 35));
  EXPECT_EQ(ValleyLength(v[0], 36), 36);
  FindValleys(std::vector<double>(36, 0.5), 1.0, &v);
  EXPECT_TRUE(v.empty());
  FindValleys(std::vector<double>{}, 1.0, &v);
  EXPECT_TRUE(v.empty());
}

TEST(VphValleys, MinimumWidthIsAnAngle) {
  const std::vector<Valley> v = {{10, 14}, {30, 3}};  // 5 beams = 50 deg; 10 beams = 100 deg
  std::vector<Valley> kept;
  KeepWideValleys(v, 36, 50.0 * kDeg, &kept);  // 50 deg >= 50 deg: kept (boundary)
  EXPECT_EQ(kept, v);
  KeepWideValleys(v, 36, 60.0 * kDeg, &kept);  // 50 deg < 60 deg: dropped
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], Valley(30, 3));
  KeepWideValleys(v, 36, 101.0 * kDeg, &kept);
  EXPECT_TRUE(kept.empty());
}

// The default W_max (10 deg) must keep a 1.5 m wide corridor (DEP's C_min = 0.8 + 2 * 0.35),
// as vph.h claims. LiDAR on the axis, walls at y = +/- 0.75, R = 0.5, D_f = 1.0, 1 deg beams.
// Wall point at bearing psi: d = 0.75 / sin(psi); it blocks (D = d - 0.5 < 1.0) only when
// d < 1.5, i.e. psi > 30 deg, and its window reaches down to psi - asin(0.5 sin(psi) / 0.75),
// which grows with psi. psi = 31: d = 1.4562, window asin(0.3433) = 20.08 deg -> down to
// 10.92 deg, so beam 11 is blocked and beam 10 free: the valley is beams -10..10, 21 beams =
// 21 deg >= 10 deg.
TEST(VphValleys, DefaultMinimumWidthKeepsAOnePointFiveMetreCorridor) {
  Scan scan = UniformScan(360);
  for (int i = 0; i < 360; ++i) {
    const double s = std::abs(std::sin(i * kDeg));
    if (s > 1e-12) scan.ranges[i] = std::min(12.0, 0.75 / s);
  }
  const std::vector<double> h = Enlarged(scan, 0.5);
  std::vector<Valley> v, kept;
  FindValleys(h, 1.0, &v);
  KeepWideValleys(v, 360, 10.0 * kDeg, &kept);
  ASSERT_EQ(kept.size(), 2u);  // ahead and behind (the corridor is symmetric)
  EXPECT_EQ(kept[0], Valley(170, 190));
  EXPECT_EQ(kept[1], Valley(350, 10));
  EXPECT_EQ(ValleyLength(kept[1], 360), 21);
  // Clipping: the edge beams see the walls at 0.75 / sin(10 deg) = 4.319 m; asin(1.5 / 4.319)
  // = 20.32 deg -> 21 beams a side > 21: the valley keeps its centre, 350 + 10 = beam 0.
  std::vector<double> r;
  SanitizeRanges(scan, &r);
  EXPECT_EQ(ClipValley(kept[1], r, 0.5, 1.0, 0.0), Valley(0, 0));
}

// ---- Step 4: clipping ----

TEST(VphClip, AngleIsAsinOfMarginOverEdgeRange) {
  // R + D_f = 0.5 + 1.5 = 2.0; asin(2 / 4) = 30 deg.
  EXPECT_NEAR(ClipAngle(4.0, 0.5, 1.5, 0.0), kPi / 6.0, 1e-12);
  // asin(2 / 12) = 9.594 deg.
  EXPECT_NEAR(ClipAngle(12.0, 0.5, 1.5, 0.0), std::asin(1.0 / 6.0), 1e-12);
  EXPECT_NEAR(ClipAngle(12.0, 0.5, 1.5, 0.0) / kDeg, 9.594, 1e-3);
  // d_edge <= R + D_f: clamped to pi/2.
  EXPECT_DOUBLE_EQ(ClipAngle(2.0, 0.5, 1.5, 0.0), kPi / 2.0);
  // A fixed angle replaces the law.
  EXPECT_DOUBLE_EQ(ClipAngle(4.0, 0.5, 1.5, 0.2), 0.2);
}

TEST(VphClip, BeamsRemovedAreThoseBelowTheAngle) {
  EXPECT_EQ(ClipBeams(30.0 * kDeg, 360), 30);  // offsets 0..29 below 30 deg
  EXPECT_EQ(ClipBeams(9.594 * kDeg, 360), 10);  // offsets 0..9 below 9.594 deg
  EXPECT_EQ(ClipBeams(0.0, 360), 0);
  EXPECT_EQ(ClipBeams(30.0 * kDeg, 36), 3);   // 30 / 10 = 3
  EXPECT_EQ(ClipBeams(25.0 * kDeg, 36), 3);   // ceil(2.5)
}

TEST(VphClip, EachSideByItsOwnEdgeRange) {
  Scan scan = UniformScan(360);
  scan.ranges[100] = 4.0;  // right edge: asin(2 / 4) = 30 deg -> 30 beams
  scan.ranges[200] = 8.0;  // left edge: asin(2 / 8) = 14.48 deg -> 15 beams
  std::vector<double> r;
  SanitizeRanges(scan, &r);
  EXPECT_EQ(ClipValley({100, 200}, r, 0.5, 1.5, 0.0), Valley(130, 185));
  // Fixed 5 deg per side: 5 beams each.
  EXPECT_EQ(ClipValley({100, 200}, r, 0.5, 1.5, 5.0 * kDeg), Valley(105, 195));
}

TEST(VphClip, WrappingValley) {
  std::vector<double> r(360, 12.0);  // asin(2 / 12) = 9.59 deg -> 10 beams per side
  // 350..20 is 31 beams; 350 + 10 = 360 -> beam 0; 20 - 10 = 10.
  EXPECT_EQ(ClipValley({350, 20}, r, 0.5, 1.5, 0.0), Valley(0, 10));
}

TEST(VphClip, ValleyThatClipsToNothingKeepsItsCentre) {
  std::vector<double> r(360, 4.0);  // 30 beams per side
  // 100..110 is 11 beams < 60: centre 100 + (11 - 1) / 2 = 105.
  EXPECT_EQ(ClipValley({100, 110}, r, 0.5, 1.5, 0.0), Valley(105, 105));
  // 100..111 is 12 beams: centre 100 + 11 / 2 = 105 (the right one of the middle two).
  EXPECT_EQ(ClipValley({100, 111}, r, 0.5, 1.5, 0.0), Valley(105, 105));
  // Wrapping 355..5 (11 beams): centre 355 + 5 = 360 -> 0.
  EXPECT_EQ(ClipValley({355, 5}, r, 0.5, 1.5, 0.0), Valley(0, 0));
  // A full circle has no edges.
  EXPECT_EQ(ClipValley({0, 359}, r, 0.5, 1.5, 0.0), Valley(0, 359));
}

// ---- Step 5: cost ----

TEST(VphCost, WeightedAngleDistances) {
  // 1.0 * 0.3 + 1.2 * |0.3 - 0.5| = 0.3 + 0.24 = 0.54.
  EXPECT_NEAR(DirectionCost(0.3, 0.5, 1.0, 1.2), 0.54, 1e-12);
  // Wrapped: |3 - (-3)| = 6 -> 2 pi - 6 = 0.28319; 1.0 * 3 + 1.2 * 0.28319 = 3.33982.
  EXPECT_NEAR(DirectionCost(3.0, -3.0, 1.0, 1.2), 3.0 + 1.2 * (2.0 * kPi - 6.0), 1e-12);
}

TEST(VphCost, ChoosesPerTheWeights) {
  // 36 beams. Valleys 3..6 (30..60 deg) and 30..33 (300..330 deg = -60..-30 deg); goal -80 deg.
  const std::vector<Valley> v = {{3, 6}, {30, 33}};
  const double goal = -80.0 * kDeg;
  // K1 = 1, K2 = 1.2 (in deg): -60: 60 + 1.2 * 20 = 84; -30: 30 + 1.2 * 50 = 90;
  // 30: 30 + 1.2 * 110 = 162. Least: beam 30 (-60 deg), the one nearest the goal.
  EXPECT_EQ(ChooseBeam(v, 36, 0.0, goal, 1.0, 1.2), 30);
  // K1 = 2, K2 = 1.2: -30: 60 + 60 = 120; -60: 120 + 24 = 144; 30: 60 + 132 = 192.
  // Least: beam 33 (-30 deg), the one nearest the heading.
  EXPECT_EQ(ChooseBeam(v, 36, 0.0, goal, 2.0, 1.2), 33);
  EXPECT_EQ(ChooseBeam(std::vector<Valley>{}, 36, 0.0, goal, 1.0, 1.2), -1);
}

TEST(VphCost, MountYawTurnsBeamsIntoTheRobotFrame) {
  // LiDAR yawed +90 deg: beam 27 (270 deg) looks along the robot's heading (0 deg).
  // Goal at 0 deg: beam 27 costs 0; beam 0 (robot 90 deg) costs 2.2 * pi/2.
  const std::vector<Valley> v = {{0, 0}, {27, 27}};
  EXPECT_EQ(ChooseBeam(v, 36, kPi / 2.0, 0.0, 1.0, 1.2), 27);
}

// ---- Step 6: speed law ----

TEST(VphSpeed, SquareRootBrakingLaw) {
  // sqrt(2 * 0.05 * 0.4) = sqrt(0.04) = 0.2 m/s, under v_max = 0.225.
  EXPECT_NEAR(SpeedCap(0.225, 0.05, 0.4), 0.2, 1e-12);
  // sqrt(2 * 0.05 * 1.0) = 0.316 > 0.225: capped.
  EXPECT_DOUBLE_EQ(SpeedCap(0.225, 0.05, 1.0), 0.225);
  // Negative or unknown free distance: stand still.
  EXPECT_DOUBLE_EQ(SpeedCap(0.225, 0.05, -0.3), 0.0);
  EXPECT_DOUBLE_EQ(SpeedCap(0.225, 0.05, kNaN), 0.0);
}

// ---- Helpers for goal and fallback ----

TEST(VphHelpers, FreestNearestAndFreeDistanceAlong) {
  EXPECT_EQ(FreestBeam(std::vector<double>{1.0, 3.0, 3.0, 2.0}), 1);  // first of the ties
  EXPECT_EQ(FreestBeam(std::vector<double>{}), -1);
  EXPECT_EQ(NearestBeam(kPi / 2.0, 36), 9);
  EXPECT_EQ(NearestBeam(-kPi / 2.0, 36), 27);
  EXPECT_EQ(NearestBeam(4.0 * kDeg, 36), 0);   // 0.4 beams
  EXPECT_EQ(NearestBeam(3.0 * kPi, 36), 18);   // wraps to pi
  std::vector<double> h(36, 5.0);
  h[9] = 1.0;
  h[10] = 2.0;
  EXPECT_DOUBLE_EQ(FreeDistanceAlong(h, 95.0 * kDeg), 1.0);   // between 9 and 10: the smaller
  EXPECT_DOUBLE_EQ(FreeDistanceAlong(h, 90.0 * kDeg), 1.0);   // on beam 9
  EXPECT_DOUBLE_EQ(FreeDistanceAlong(h, 100.0 * kDeg), 2.0);  // on beam 10
  EXPECT_DOUBLE_EQ(FreeDistanceAlong(h, -5.0 * kDeg), 5.0);   // between 35 and 0
  EXPECT_DOUBLE_EQ(FreeDistanceAlong(std::vector<double>{}, 0.0), 0.0);
}

}  // namespace
}  // namespace depbench::planners::vph
