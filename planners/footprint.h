// Exact tests of the robot's rectangular body against scan points: how far it can turn on
// the spot about the axle, and how far it can drive straight forward or back, before it
// touches a point. Shared by DEP (docs/dep.md) and the recovery layer (docs/recovery.md).
#pragma once

#include <limits>
#include <span>

#include "planners/geometry.h"
#include "planners/robot_geometry.h"

namespace depbench::planners {

/// How far the body (inflated by a margin on every side) can turn on the spot about the
/// axle before it touches a point, radians, each way. Exact for point obstacles (the circle
/// each point sweeps against the rectangle), not sampled.
struct TurnLimits {
  double ccw = 0.0;  // largest clear counter-clockwise turn; -1 when a point is inside now
  double cw = 0.0;   // same, clockwise (a positive number)
  /// Turns of at least this size (radians) may also go the long way round (2 pi - |turn|
  /// the other way) when that way is clear; infinity: the shorter way only.
  double long_way_min = std::numeric_limits<double>::infinity();
  /// True when a turn of `turn` radians (CCW positive, |turn| <= pi) stays clear, the
  /// shorter way or (|turn| >= long_way_min) the long way round.
  bool Allows(double turn) const { return Way(turn) != 0; }
  /// Which way to turn for `turn`: +1 CCW, -1 CW, 0 blocked both ways. The shorter way when
  /// clear; `prefer` (+1, -1) wins when both are clear and it is one of them.
  int Way(double turn, int prefer = 0) const;
};

/// Radius of the disc the body, inflated by `margin`, sweeps turning about the axle, metres:
/// points farther away cannot limit a turn.
double TurnReach(const RobotGeometry& robot, double margin);

/// TurnLimits of the body inflated by `margin` (metres) against `points` in the robot frame
/// (axle origin, x forward). A point strictly inside the inflated body gives {-1, -1}.
TurnLimits BodyTurnLimits(std::span<const Vec2> points, const RobotGeometry& robot,
                          double margin);

/// The body inflated by a margin, as AddTurnPoint needs it: taken once for many points.
struct TurnBody {
  TurnBody(const RobotGeometry& robot, double margin);
  double front;   // robot.front + margin, metres
  double rear;    // robot.rear + margin, metres
  double half;    // robot.half_width() + margin, metres
  double reach2;  // TurnReach(robot, margin) squared, m^2
};

/// Narrows `limits` (start it at {inf, inf}) by one point in the robot frame; false (and
/// `limits` set to {-1, -1}) when the point is strictly inside the inflated body. What
/// BodyTurnLimits does per point, for callers that transform points on the fly.
bool AddTurnPoint(const Vec2& point, const TurnBody& body, TurnLimits* limits);
bool AddTurnPoint(const Vec2& point, const RobotGeometry& robot, double margin,
                  TurnLimits* limits);

/// How far the body can drive straight, metres, keeping `margin` ahead of its moving edge:
/// `direction` +1 forward, -1 backward. Exact: the swept area of a straight move is the
/// body's rectangle stretched along x, so only points in the band of half-width half-width +
/// margin beyond the moving edge count (a point alongside the body stays alongside). 0 when a
/// point is inside the bare body now or within `margin` of the moving edge; `limit` when
/// nothing is in the way within `limit` metres.
double StraightClearance(std::span<const Vec2> points, const RobotGeometry& robot,
                         double margin, int direction, double limit);

}  // namespace depbench::planners
