#include "sim/moving_obstacles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/static_geometry.h"

namespace depbench::sim {
namespace {

std::vector<Vec2> Ccw(std::vector<Vec2> p) {
  if (SignedArea(p) < 0.0) std::reverse(p.begin(), p.end());
  return p;
}

// Point i of the path's segment sequence (loop: the first point again after the last).
const Vec2& PathPoint(const MovingObstacle& m, std::size_t i) {
  return m.path[i % m.path.size()];
}

std::size_t Segments(const MovingObstacle& m) {
  return m.mode == PathMode::kLoop ? m.path.size() : m.path.size() - 1;
}

double SegmentTime(const MovingObstacle& m, std::size_t i) {
  return (PathPoint(m, i + 1) - PathPoint(m, i)).norm() / SegmentSpeed(m, i);
}

double Duration(const MovingObstacle& m) {
  double d = 0.0;
  for (std::size_t i = 0; i < Segments(m); ++i) d += SegmentTime(m, i);
  return d;
}

// Position and velocity at time u in [0, duration] of one forward pass (no allocation: the
// simulation calls this every physics step).
void Forward(const MovingObstacle& m, double u, Vec2* p, Vec2* v) {
  const std::size_t segments = Segments(m);
  double begin = 0.0;
  std::size_t i = 0;
  double span = SegmentTime(m, 0);
  while (i + 1 < segments && u >= begin + span) {
    begin += span;
    ++i;
    span = SegmentTime(m, i);
  }
  const double f = span > 0.0 ? std::clamp((u - begin) / span, 0.0, 1.0) : 1.0;
  const Vec2& a = PathPoint(m, i);
  const Vec2& b = PathPoint(m, i + 1);
  *p = a + f * (b - a);
  const double length = (b - a).norm();
  *v = length > 0.0 ? Vec2((b - a) * (SegmentSpeed(m, i) / length)) : Vec2::Zero();
}

// The reference point's interval along one axis inside the region, and the folded
// coordinate and its velocity sign at `u` = start + velocity * t.
void Fold(double u, double lo, double hi, double* x, double* sign) {
  const double w = hi - lo;
  if (!(w > 0.0)) {
    *x = lo;
    *sign = 0.0;
    return;
  }
  double r = std::fmod(u - lo, 2.0 * w);
  if (r < 0.0) r += 2.0 * w;
  if (r <= w) {
    *x = lo + r;
    *sign = 1.0;
  } else {
    *x = lo + (2.0 * w - r);
    *sign = -1.0;
  }
}

void Scripted(const MovingObstacle& m, double t, const std::pair<Vec2, Vec2>& bounds, Vec2* p,
              Vec2* v) {
  const double time = t + m.phase;
  if (m.motion == MoverMotion::kVelocity) {
    const auto [lo, hi] = m.region.value_or(bounds);
    const Vec2 h = MoverHalfExtents(m.shape);
    double x = 0.0, y = 0.0, sx = 0.0, sy = 0.0;
    Fold(m.start.x() + m.velocity.x() * time, lo.x() + h.x(), hi.x() - h.x(), &x, &sx);
    Fold(m.start.y() + m.velocity.y() * time, lo.y() + h.y(), hi.y() - h.y(), &y, &sy);
    *p = Vec2(x, y);
    *v = Vec2(sx * m.velocity.x(), sy * m.velocity.y());
    return;
  }
  const double duration = m.path.size() < 2 || m.speeds.empty() ? 0.0 : Duration(m);
  if (!(duration > 0.0)) {
    *p = m.path.empty() ? Vec2::Zero() : m.path.front();
    *v = Vec2::Zero();
    return;
  }
  switch (m.mode) {
    case PathMode::kOnce:
      if (time >= duration) {
        *p = m.path.back();
        *v = Vec2::Zero();
        return;
      }
      Forward(m, time, p, v);
      return;
    case PathMode::kLoop:
      Forward(m, std::fmod(time, duration), p, v);
      return;
    case PathMode::kPingPong: {
      // The way back is the way out run backwards: at T + w it is where it was at T - w.
      const double r = std::fmod(time, 2.0 * duration);
      if (r < duration) {
        Forward(m, r, p, v);
      } else {
        Forward(m, 2.0 * duration - r, p, v);
        *v = -*v;
      }
      return;
    }
  }
}

}  // namespace

std::string MoverLabel(const MovingObstacle& mover, std::size_t index) {
  return mover.name.empty() ? "mover" + std::to_string(index) : mover.name;
}

double SegmentSpeed(const MovingObstacle& mover, std::size_t segment) {
  if (mover.speeds.empty()) return 0.0;
  return mover.speeds.size() == 1 ? mover.speeds[0]
                                  : mover.speeds[std::min(segment, mover.speeds.size() - 1)];
}

Vec2 ScriptedPosition(const MovingObstacle& mover, double t, const std::pair<Vec2, Vec2>& bounds) {
  Vec2 p, v;
  Scripted(mover, t, bounds, &p, &v);
  return p;
}

Vec2 ScriptedVelocity(const MovingObstacle& mover, double t, const std::pair<Vec2, Vec2>& bounds) {
  Vec2 p, v;
  Scripted(mover, t, bounds, &p, &v);
  return v;
}

Vec2 InitialPosition(const MovingObstacle& mover, const std::pair<Vec2, Vec2>& bounds) {
  if (mover.motion == MoverMotion::kSocialForce) {
    return mover.path.empty() ? Vec2::Zero() : mover.path.front();
  }
  return ScriptedPosition(mover, 0.0, bounds);
}

std::vector<Vec2> MoverPolygon(const MoverShape& shape, const Vec2& position) {
  std::vector<Vec2> out;
  if (shape.kind == MoverShape::Kind::kCircle) return out;
  if (shape.kind == MoverShape::Kind::kBox) {
    const double c = std::cos(shape.angle), s = std::sin(shape.angle);
    const double hx = 0.5 * shape.size.x(), hy = 0.5 * shape.size.y();
    for (const Vec2& l : {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)}) {
      out.push_back(position + Vec2(c * l.x() - s * l.y(), s * l.x() + c * l.y()));
    }
    return out;
  }
  for (const Vec2& p : shape.points) out.push_back(position + p);
  return Ccw(std::move(out));
}

Vec2 MoverHalfExtents(const MoverShape& shape) {
  // No allocation: velocity movers need it every physics step.
  switch (shape.kind) {
    case MoverShape::Kind::kCircle:
      return Vec2(shape.radius, shape.radius);
    case MoverShape::Kind::kBox: {
      const double c = std::fabs(std::cos(shape.angle)), s = std::fabs(std::sin(shape.angle));
      const double hx = 0.5 * shape.size.x(), hy = 0.5 * shape.size.y();
      return Vec2(c * hx + s * hy, s * hx + c * hy);
    }
    case MoverShape::Kind::kPolygon: {
      Vec2 h = Vec2::Zero();
      for (const Vec2& p : shape.points) h = h.cwiseMax(p.cwiseAbs());
      return h;
    }
  }
  return Vec2::Zero();
}

double BodyToMoverDistance(const std::vector<Vec2>& body, const MoverShape& shape,
                           const Vec2& position) {
  const std::vector<Vec2> b = Ccw(body);
  if (shape.kind != MoverShape::Kind::kCircle) {
    const double gap = ConvexGap(b, MoverPolygon(shape, position));
    return gap <= 0.0 ? 0.0 : gap;  // touching or overlapping: 0
  }
  return std::max(0.0, ConvexCircleGap(b, position, shape.radius));
}

}  // namespace depbench::sim
