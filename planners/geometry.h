// Plain 2D geometry shared by planners, sim and report. REP-103: x forward, y left,
// angles counter-clockwise in radians.
#pragma once

#include <algorithm>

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

/// Bearing of a parent-frame point seen from `frame`, rad in [-pi, pi] (0 for the frame's
/// own origin).
double BearingFrom(const Pose2& frame, const Vec2& parent);

/// True when every component is finite.
bool IsFinite(const Pose2& p);
bool IsFinite(const Vec2& v);

/// z of the cross product a x b (positive when b lies counter-clockwise of a), m^2.
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Distance from `p` to the segment a-b (a point when a == b), metres.
inline double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace depbench::planners
