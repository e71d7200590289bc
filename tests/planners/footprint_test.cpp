// The exact body tests of planners/footprint.h on hand-placed points. Body: the default
// RobotGeometry, half-width 0.4, front 0.65, rear 0.15 (robot frame, axle at the origin).
#include "planners/footprint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <numbers>
#include <vector>

namespace depbench::planners {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-9;

TEST(Footprint, StraightClearanceForwardAndBack) {
  const RobotGeometry robot;
  const std::vector<Vec2> ahead = {{1.0, 0.0}};
  // The front edge at 0.65: 0.35 m to go; with a 0.05 m margin 0.30.
  EXPECT_NEAR(StraightClearance(ahead, robot, 0.0, +1, 5.0), 0.35, kTol);
  EXPECT_NEAR(StraightClearance(ahead, robot, 0.05, +1, 5.0), 0.30, kTol);
  // Nothing behind: the limit.
  EXPECT_NEAR(StraightClearance(ahead, robot, 0.0, -1, 5.0), 5.0, kTol);
  // Behind at x = -0.5, y = 0.1: the rear edge at -0.15 has 0.35 m; margin 0.05: 0.30.
  const std::vector<Vec2> behind = {{-0.5, 0.1}};
  EXPECT_NEAR(StraightClearance(behind, robot, 0.0, -1, 5.0), 0.35, kTol);
  EXPECT_NEAR(StraightClearance(behind, robot, 0.05, -1, 5.0), 0.30, kTol);
  // Beside the swept band (|y| = 0.42 >= 0.4 + 0.0), never in the way; inside 0.4 + 0.05.
  const std::vector<Vec2> side = {{-0.5, 0.42}};
  EXPECT_NEAR(StraightClearance(side, robot, 0.0, -1, 5.0), 5.0, kTol);
  EXPECT_NEAR(StraightClearance(side, robot, 0.05, -1, 5.0), 0.30, kTol);
  // Alongside the body within the margin (x between the edges): a straight move keeps it
  // alongside, so it limits neither way.
  const std::vector<Vec2> alongside = {{0.3, 0.42}};
  EXPECT_NEAR(StraightClearance(alongside, robot, 0.05, -1, 5.0), 5.0, kTol);
  EXPECT_NEAR(StraightClearance(alongside, robot, 0.05, +1, 5.0), 5.0, kTol);
  // Within the margin behind the rear edge (x = -0.17, edge + margin at -0.2): no room.
  const std::vector<Vec2> close = {{-0.17, 0.0}};
  EXPECT_EQ(StraightClearance(close, robot, 0.05, -1, 5.0), 0.0);
  // A point inside the body: no move at all.
  const std::vector<Vec2> inside = {{0.3, 0.0}};
  EXPECT_EQ(StraightClearance(inside, robot, 0.0, -1, 5.0), 0.0);
}

TEST(Footprint, TurnLimitsOfAPointBesideTheAxle) {
  // Point (0, 0.6): on its circle (rho 0.6) the body covers body angles |u| < asin(0.4/0.6)
  // = 0.729728 (the front edge 0.65 >= rho does not cut; the rear edge cuts at
  // acos(-0.15/0.6) = 1.823477, beyond it). The point sits at u = pi/2. Turning CCW moves
  // it to pi/2 - t: it enters at t = pi/2 - 0.729728 = 0.841069. Turning CW it must go
  // round behind: to 2 pi - 0.729728 - pi/2 = 3.982661.
  const RobotGeometry robot;
  const std::vector<Vec2> p = {{0.0, 0.6}};
  const TurnLimits limits = BodyTurnLimits(p, robot, 0.0);
  const double a = std::asin(0.4 / 0.6);
  EXPECT_NEAR(limits.ccw, kPi / 2.0 - a, kTol);
  EXPECT_NEAR(limits.cw, 2.0 * kPi - a - kPi / 2.0, kTol);
  EXPECT_TRUE(limits.Allows(0.8));
  EXPECT_FALSE(limits.Allows(0.9));
  EXPECT_TRUE(limits.Allows(-3.0));
  // Shorter way only (default): a CCW turn of 2.5 is blocked. Long way allowed from 0 rad:
  // 2 pi - 2.5 = 3.783 CW < 3.983, free; a CCW turn of 1.0 would need 5.283 CW: blocked.
  EXPECT_EQ(limits.Way(2.5), 0);
  TurnLimits either = limits;
  either.long_way_min = 0.0;
  EXPECT_EQ(either.Way(2.5), -1);
  EXPECT_EQ(either.Way(1.0), 0);
  EXPECT_EQ(either.Way(0.5), +1);
  // Both ways free for a CW turn of 2.5 (short: 2.5 < 3.98; long: 3.78 CCW > 0.84, no):
  // only the short way.
  EXPECT_EQ(either.Way(-2.5, +1), -1);
  // A point out of the swept disc (hypot(0.65, 0.4) = 0.763) never limits a turn.
  const std::vector<Vec2> far = {{0.0, 0.8}};
  EXPECT_TRUE(std::isinf(BodyTurnLimits(far, robot, 0.0).ccw));
  // With a 0.05 m margin the disc is hypot(0.7, 0.45) = 0.832: now it does.
  EXPECT_FALSE(std::isinf(BodyTurnLimits(far, robot, 0.05).ccw));
}

TEST(Footprint, TurnLimitsOfAPointInsideTheBody) {
  const RobotGeometry robot;
  const std::vector<Vec2> p = {{0.5, 0.3}};
  const TurnLimits limits = BodyTurnLimits(p, robot, 0.0);
  EXPECT_EQ(limits.ccw, -1.0);
  EXPECT_EQ(limits.cw, -1.0);
  EXPECT_FALSE(limits.Allows(0.0));
}

TEST(Footprint, TurnLimitsAheadOfTheFrontCorner) {
  // Point (0.7, 0.0), rho 0.7: inside set is cos u < 0.65/0.7 fails for small u... the body
  // covers u with cos u < 0.65 / 0.7 (beyond the front edge's reach) and |sin u| < 0.4 / 0.7:
  // u in (acos(0.928571), asin(0.571429)) = (0.379009, 0.608213). The point is at u = 0, so
  // either way it enters at 0.379009 rad.
  const RobotGeometry robot;
  const std::vector<Vec2> p = {{0.7, 0.0}};
  const TurnLimits limits = BodyTurnLimits(p, robot, 0.0);
  EXPECT_NEAR(limits.ccw, std::acos(0.65 / 0.7), kTol);
  EXPECT_NEAR(limits.cw, std::acos(0.65 / 0.7), kTol);
}

// The turn limits as first written: fmod in every travel and the reach per point. The fast
// path (fmod skipped below 2 pi, the body taken once) must give the same bits.
TurnLimits PlainTurnLimits(const std::vector<Vec2>& points, const RobotGeometry& robot,
                           double margin) {
  const auto travel = [](double from, double to, double sign) {
    const double t = std::fmod(sign * (to - from), 2.0 * kPi);
    return t < 0.0 ? t + 2.0 * kPi : t;
  };
  TurnLimits limits{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const double front = robot.front + margin, rear = robot.rear + margin;
  const double half = robot.half_width() + margin;
  for (const Vec2& p : points) {
    const double rho2 = p.x() * p.x() + p.y() * p.y();
    const double reach = TurnReach(robot, margin);
    if (rho2 >= reach * reach) continue;
    if (p.x() > -rear && p.x() < front && std::abs(p.y()) < half) return {-1.0, -1.0};
    const double rho = std::sqrt(rho2);
    const double a = half >= rho ? kPi / 2.0 : std::asin(half / rho);
    const double b = front >= rho ? 0.0 : std::acos(front / rho);
    const double c = rear >= rho ? kPi : std::acos(-rear / rho);
    const double spans[2][2] = {{b, std::min(a, c)}, {std::max(kPi - a, b), c}};
    const double phi = std::atan2(p.y(), p.x());
    for (const auto& span : spans) {
      if (!(span[0] < span[1])) continue;
      for (const double mirror : {+1.0, -1.0}) {
        const double lo = mirror > 0.0 ? span[0] : -span[1];
        const double hi = mirror > 0.0 ? span[1] : -span[0];
        limits.ccw = std::min(limits.ccw, travel(phi, hi, -1.0));
        limits.cw = std::min(limits.cw, travel(phi, lo, +1.0));
      }
    }
  }
  return limits;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Footprint, TurnLimitsFastPathHasThePlainBits) {
  std::mt19937_64 rng(23);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1p-53);
  };
  RobotGeometry robot;  // the paper robot
  for (int round = 0; round < 400; ++round) {
    const double margin = round % 4 == 0 ? 0.0 : uniform(0.0, 0.2);
    std::vector<Vec2> points;
    for (int k = 0; k < 12; ++k) {
      // Around the swept disc, a few on the axes and corners' angles exactly.
      const double r = uniform(0.45, 1.0);
      const double t = k % 6 == 0 ? (k / 6) * kPi : uniform(-kPi, kPi);
      points.emplace_back(r * std::cos(t), r * std::sin(t));
    }
    const TurnLimits fast = BodyTurnLimits(points, robot, margin);
    const TurnLimits plain = PlainTurnLimits(points, robot, margin);
    EXPECT_TRUE(SameBits(fast.ccw, plain.ccw)) << round << ": " << fast.ccw << " " << plain.ccw;
    EXPECT_TRUE(SameBits(fast.cw, plain.cw)) << round << ": " << fast.cw << " " << plain.cw;
    TurnLimits one{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (const Vec2& p : points) {
      if (!AddTurnPoint(p, TurnBody(robot, margin), &one)) break;
    }
    EXPECT_TRUE(SameBits(one.ccw, plain.ccw)) << round;
    EXPECT_TRUE(SameBits(one.cw, plain.cw)) << round;
  }
}

}  // namespace
}  // namespace depbench::planners
