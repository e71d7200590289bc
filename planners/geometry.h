// Plain 2D geometry shared by planners, sim and report. REP-103: x forward, y left,
// angles counter-clockwise in radians.
#pragma once

#include <Eigen/Core>

namespace depbench::planners {

/// A point or vector in metres.
using Vec2 = Eigen::Vector2d;

/// A planar pose: position in metres, heading in radians (CCW from +x).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return Vec2(x, y); }
};

/// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

/// Maps a point given in `frame`'s coordinates to the frame `frame` is expressed in.
Vec2 ToParent(const Pose2& frame, const Vec2& local);

/// Maps a point from the parent frame into `frame`'s coordinates.
Vec2 ToLocal(const Pose2& frame, const Vec2& parent);

/// Pose `b` (given in frame `a`) expressed in `a`'s parent frame.
Pose2 Compose(const Pose2& a, const Pose2& b);

/// True when every component is finite.
bool IsFinite(const Pose2& p);
bool IsFinite(const Vec2& v);

}  // namespace depbench::planners
