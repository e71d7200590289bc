#include "planners/footprint.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace depbench::planners {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Smallest turn >= 0 from body angle `from` to reach `to`, moving by `sign` (+1: the point's
// body angle grows, i.e. the body turns clockwise).
double Travel(double from, double to, double sign) {
  const double d = sign * (to - from);
  // fmod returns d itself when |d| < 2 pi (exactly, as the standard says), which holds for
  // every finite call here (both angles lie in [-pi, pi]); the call is skipped then.
  const double t = std::abs(d) < kTwoPi ? d : std::fmod(d, kTwoPi);
  return t < 0.0 ? t + kTwoPi : t;
}

}  // namespace

int TurnLimits::Way(double turn, int prefer) const {
  const bool short_ok = turn >= 0.0 ? turn < ccw : -turn < cw;
  const int short_way = turn >= 0.0 ? +1 : -1;
  // The long way: 2 pi - |turn| in the other direction.
  const bool long_ok = std::abs(turn) >= long_way_min &&
                       (turn >= 0.0 ? kTwoPi - turn < cw : kTwoPi + turn < ccw);
  if (short_ok && long_ok && prefer == -short_way) return prefer;
  if (short_ok) return short_way;
  if (long_ok) return -short_way;
  return 0;
}

double TurnReach(const RobotGeometry& robot, double margin) {
  return std::hypot(std::max(robot.front, robot.rear) + margin, robot.half_width() + margin);
}

TurnBody::TurnBody(const RobotGeometry& robot, double margin)
    : front(robot.front + margin),
      rear(robot.rear + margin),
      half(robot.half_width() + margin),
      reach2(TurnReach(robot, margin) * TurnReach(robot, margin)) {}

bool AddTurnPoint(const Vec2& point, const RobotGeometry& robot, double margin,
                  TurnLimits* limits) {
  return AddTurnPoint(point, TurnBody(robot, margin), limits);
}

bool AddTurnPoint(const Vec2& point, const TurnBody& body, TurnLimits* limits) {
  const double front = body.front;
  const double rear = body.rear;
  const double half = body.half;
  const double px = point.x();
  const double py = point.y();
  const double rho2 = px * px + py * py;
  if (rho2 >= body.reach2) return true;  // out of the swept disc: most points stop here
  if (px > -rear && px < front && std::abs(py) < half) {
    limits->ccw = limits->cw = -1.0;
    return false;
  }
  const double rho = std::sqrt(rho2);
  // On the circle of radius rho, body angle u = |psi| lies inside the body when
  // |sin u| < half / rho, cos u < front / rho and cos u > -rear / rho: each bound is an
  // interval in u in [0, pi], so the inside set is at most two u-intervals, (lo1, hi1) by the
  // front half and (lo2, hi2) by the rear half, mirrored to negative psi.
  const double a = half >= rho ? kPi / 2.0 : std::asin(half / rho);
  const double b = front >= rho ? 0.0 : std::acos(front / rho);
  const double c = rear >= rho ? kPi : std::acos(-rear / rho);
  const double spans[2][2] = {{b, std::min(a, c)}, {std::max(kPi - a, b), c}};
  const double phi = std::atan2(py, px);
  for (const auto& span : spans) {
    if (!(span[0] < span[1])) continue;
    for (const double mirror : {+1.0, -1.0}) {
      const double lo = mirror > 0.0 ? span[0] : -span[1];
      const double hi = mirror > 0.0 ? span[1] : -span[0];
      // Turning the body CCW by t moves the point's body angle to phi - t: it enters the
      // interval at hi. Turning CW it moves to phi + t and enters at lo.
      limits->ccw = std::min(limits->ccw, Travel(phi, hi, -1.0));
      limits->cw = std::min(limits->cw, Travel(phi, lo, +1.0));
    }
  }
  return true;
}

TurnLimits BodyTurnLimits(std::span<const Vec2> points, const RobotGeometry& robot,
                          double margin) {
  TurnLimits limits{kInf, kInf};
  const TurnBody body(robot, margin);
  for (const Vec2& p : points) {
    if (!AddTurnPoint(p, body, &limits)) return limits;
  }
  return limits;
}

double StraightClearance(std::span<const Vec2> points, const RobotGeometry& robot,
                         double margin, int direction, double limit) {
  const double front = robot.front + margin;
  const double rear = robot.rear + margin;
  const double half = robot.half_width() + margin;
  double clear = limit;
  for (const Vec2& p : points) {
    if (!(std::abs(p.y()) < half)) continue;  // beside the swept band
    // Inside the bare body: touching now. Alongside it (within the margin, between the
    // edges): a straight move keeps it alongside, so it never enters.
    if (p.x() > -robot.rear && p.x() < robot.front) {
      if (std::abs(p.y()) < robot.half_width()) return 0.0;
      continue;
    }
    // Ahead of the front edge (forward) or behind the rear edge (backward), inflated.
    const double gap = direction > 0 ? p.x() - front : -rear - p.x();
    if (direction > 0 ? p.x() >= robot.front : p.x() <= -robot.rear) {
      clear = std::min(clear, std::max(0.0, gap));
    }
  }
  return std::max(0.0, clear);
}

}  // namespace depbench::planners
