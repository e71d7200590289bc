#include "sim/static_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <variant>

namespace depbench::sim {
namespace {

// Wall segments shorter than this are refused, metres (a zero-length segment has no heading).
constexpr double kMinSegment = 1e-6;

using planners::Cross;

std::string Where(std::size_t index) { return "world.obstacles[" + std::to_string(index) + "]"; }

void SetBounds(StaticPrimitive& p) {
  if (p.kind == StaticPrimitive::Kind::kCircle) {
    p.lo = p.center - Vec2(p.radius, p.radius);
    p.hi = p.center + Vec2(p.radius, p.radius);
    return;
  }
  const double inf = std::numeric_limits<double>::infinity();
  p.lo = Vec2(inf, inf);
  p.hi = Vec2(-inf, -inf);
  for (const Vec2& q : p.points) {
    p.lo = p.lo.cwiseMin(q);
    p.hi = p.hi.cwiseMax(q);
  }
}

StaticPrimitive PolygonPiece(std::size_t obstacle, std::vector<Vec2> points) {
  if (SignedArea(points) < 0.0) std::reverse(points.begin(), points.end());
  StaticPrimitive p;
  p.kind = StaticPrimitive::Kind::kPolygon;
  p.obstacle = obstacle;
  p.points = std::move(points);
  SetBounds(p);
  return p;
}

StaticPrimitive CirclePiece(std::size_t obstacle, const Vec2& center, double radius) {
  StaticPrimitive p;
  p.kind = StaticPrimitive::Kind::kCircle;
  p.obstacle = obstacle;
  p.center = center;
  p.radius = radius;
  SetBounds(p);
  return p;
}

// A rectangle given by its corners (counter-clockwise) and by the centre, half extents and
// rotation Box2D builds it from.
StaticPrimitive RectanglePiece(std::size_t obstacle, std::vector<Vec2> corners, const Vec2& center,
                               const Vec2& half_size, double angle) {
  StaticPrimitive p = PolygonPiece(obstacle, std::move(corners));
  p.is_rectangle = true;
  p.box_center = center;
  p.half_size = half_size;
  p.angle = angle;
  return p;
}

void CheckPolygon(const std::vector<Vec2>& points, const std::string& where) {
  if (points.size() < 3 || points.size() > 8) {
    throw std::invalid_argument(where + ": a polygon needs 3 to 8 points, got " +
                                std::to_string(points.size()));
  }
  if (!IsConvex(points, kMinPolygonEdge)) {
    throw std::invalid_argument(where +
                                ": the polygon is not convex (or has vertices under 1 cm apart)");
  }
}

// Closes the outer side of the corner at joint `p` between a segment along unit `d1` and
// the next along unit `d2` (both rectangles already cover the inner side). Up to a 90 degree
// turn the corner is mitred (sharp, as a built wall); beyond, bevelled, so a hairpin does
// not grow a long spike. When the filler would be too small for a Box2D polygon, a disc of
// the wall's half-thickness fills it instead: for such small turns the disc and the mitre
// differ by under h (1/cos(phi/2) - 1) < 0.2 mm at h = 5 cm.
void AddJoint(std::size_t obstacle, const Vec2& p, const Vec2& d1, const Vec2& d2, double h,
              const std::string& where, std::vector<StaticPrimitive>& out) {
  const double phi = std::atan2(Cross(d1, d2), d1.dot(d2));  // signed turn, rad
  if (std::abs(phi) < 1e-9) return;                          // straight on: nothing open
  auto outer = [phi](const Vec2& d) {                        // normal on the corner's outside
    return phi > 0.0 ? Vec2(d.y(), -d.x()) : Vec2(-d.y(), d.x());
  };
  const Vec2 a = p + h * outer(d1);
  const Vec2 b = p + h * outer(d2);
  const double turn = std::abs(phi);
  std::vector<Vec2> filler;
  double min_edge = 0.0;
  if (turn <= 0.5 * std::numbers::pi) {
    const Vec2 m = p + (h / std::cos(0.5 * turn)) * (outer(d1) + outer(d2)).normalized();
    filler = {p, a, m, b};
    min_edge = h * std::tan(0.5 * turn);
  } else {
    filler = {p, a, b};
    min_edge = std::min(h, 2.0 * h * std::sin(0.5 * turn));
  }
  if (min_edge < kMinPolygonEdge) {
    out.push_back(CirclePiece(obstacle, p, h));
    return;
  }
  CheckPolygon(filler, where);
  out.push_back(PolygonPiece(obstacle, std::move(filler)));
}

void AddWall(std::size_t obstacle, const Wall& wall, std::vector<StaticPrimitive>& out) {
  const std::string where = Where(obstacle);
  const std::size_t n = wall.points.size();
  if (n < 2) throw std::invalid_argument(where + ": a wall needs at least 2 points");
  if (!(wall.thickness > 0.0) || !std::isfinite(wall.thickness)) {
    throw std::invalid_argument(where + ".thickness: must be a positive number of metres");
  }
  const double h = 0.5 * wall.thickness;
  std::vector<Vec2> dirs;
  dirs.reserve(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2& a = wall.points[i];
    const Vec2& b = wall.points[i + 1];
    const Vec2 d = b - a;
    const double len = d.norm();
    if (!(len >= kMinSegment)) {
      throw std::invalid_argument(where + ".points[" + std::to_string(i + 1) +
                                  "]: repeats the previous point (zero-length segment)");
    }
    const Vec2 u = d / len;
    const Vec2 normal = Vec2(-u.y(), u.x()) * h;
    out.push_back(RectanglePiece(obstacle, {a - normal, b - normal, b + normal, a + normal},
                                 0.5 * (a + b), Vec2(0.5 * len, h), std::atan2(d.y(), d.x())));
    dirs.push_back(u);
  }
  for (std::size_t j = 1; j + 1 < n; ++j) {
    AddJoint(obstacle, wall.points[j], dirs[j - 1], dirs[j], h, where, out);
  }
  // A closed polyline (last point on the first) also has a corner at its start.
  if (n >= 4 && (wall.points.front() - wall.points.back()).norm() < kMinSegment) {
    AddJoint(obstacle, wall.points.front(), dirs.back(), dirs.front(), h, where, out);
  }
}

}  // namespace

double SignedArea(const std::vector<Vec2>& points) {
  double twice = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    twice += Cross(points[i], points[(i + 1) % points.size()]);
  }
  return 0.5 * twice;
}

double ConvexSeparation(const std::vector<Vec2>& poly, const Vec2& p) {
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    const Vec2 n = Vec2(e.y(), -e.x()).normalized();  // outward for counter-clockwise
    best = std::max(best, n.dot(p - poly[i]));
  }
  return best;
}

double ConvexGap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double sep = -kInf;
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<Vec2>& p = pass == 0 ? a : b;
    const std::vector<Vec2>& q = pass == 0 ? b : a;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2 e = p[(i + 1) % p.size()] - p[i];
      const Vec2 n = Vec2(e.y(), -e.x()).normalized();
      double m = kInf;
      for (const Vec2& v : q) m = std::min(m, n.dot(v - p[i]));
      sep = std::max(sep, m);
    }
  }
  if (sep <= 0.0) return sep;
  // Apart: the closest pair is a vertex of one against an edge of the other.
  double d = kInf;
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<Vec2>& p = pass == 0 ? a : b;
    const std::vector<Vec2>& q = pass == 0 ? b : a;
    for (const Vec2& v : q) {
      for (std::size_t i = 0; i < p.size(); ++i) {
        d = std::min(d, planners::PointSegmentDistance(v, p[i], p[(i + 1) % p.size()]));
      }
    }
  }
  return d;
}

double ConvexCircleGap(const std::vector<Vec2>& poly, const Vec2& centre, double radius) {
  const double sep = ConvexSeparation(poly, centre);
  if (sep <= 0.0) return sep - radius;  // centre inside the polygon
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    d = std::min(d, planners::PointSegmentDistance(centre, poly[i], poly[(i + 1) % poly.size()]));
  }
  return d - radius;
}

bool IsConvex(const std::vector<Vec2>& points, double min_edge) {
  const std::size_t n = points.size();
  if (n < 3) return false;
  const double sign = SignedArea(points) > 0.0 ? 1.0 : -1.0;
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = points[i] - points[(i + n - 1) % n];
    const Vec2 e2 = points[(i + 1) % n] - points[i];
    if (!(e2.norm() >= min_edge)) return false;
    const double c = sign * Cross(e1, e2);
    if (c < -1e-12 * e1.norm() * e2.norm()) return false;  // a reflex vertex
    turning += std::atan2(c, e1.dot(e2));
  }
  // Turning once around: a self-crossing star turns consistently but twice.
  return std::abs(turning - 2.0 * std::numbers::pi) < 1e-6;
}

StaticGeometry BuildStaticGeometry(const WorldConfig& world) {
  StaticGeometry g;
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& o = world.obstacles[i];
    const std::string where = Where(i);
    if (const auto* wall = std::get_if<Wall>(&o)) {
      AddWall(i, *wall, g.primitives);
    } else if (const auto* box = std::get_if<Box>(&o)) {
      if (!(box->size.x() > 0.0) || !(box->size.y() > 0.0)) {
        throw std::invalid_argument(where + ".size: both extents must be positive metres");
      }
      const double c = std::cos(box->angle), s = std::sin(box->angle);
      const double hx = 0.5 * box->size.x(), hy = 0.5 * box->size.y();
      std::vector<Vec2> corners;
      for (const Vec2& l : {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)}) {
        corners.push_back(box->center + Vec2(c * l.x() - s * l.y(), s * l.x() + c * l.y()));
      }
      g.primitives.push_back(
          RectanglePiece(i, std::move(corners), box->center, Vec2(hx, hy), box->angle));
    } else if (const auto* circle = std::get_if<Circle>(&o)) {
      if (!(circle->radius > 0.0)) {
        throw std::invalid_argument(where + ".radius: must be positive metres");
      }
      g.primitives.push_back(CirclePiece(i, circle->center, circle->radius));
    } else if (const auto* poly = std::get_if<Polygon>(&o)) {
      CheckPolygon(poly->points, where);
      g.primitives.push_back(PolygonPiece(i, poly->points));
    }
  }
  if (world.map) {
    // Map rectangles are axis-aligned in the map frame, so they are Box2D boxes too.
    const GridMap& map = *world.map;
    const double angle = map.config.origin.theta;
    const double c = std::cos(angle), s = std::sin(angle);
    g.primitives.reserve(g.primitives.size() + map.rects.size());
    for (std::size_t k = 0; k < map.rects.size(); ++k) {
      const Vec2 center = map.RectCenter(map.rects[k]);
      const Vec2 half = 0.5 * map.RectSize(map.rects[k]);
      std::vector<Vec2> corners;
      for (const Vec2& l : {Vec2(-half.x(), -half.y()), Vec2(half.x(), -half.y()),
                            Vec2(half.x(), half.y()), Vec2(-half.x(), half.y())}) {
        corners.push_back(center + Vec2(c * l.x() - s * l.y(), s * l.x() + c * l.y()));
      }
      g.primitives.push_back(
          RectanglePiece(world.obstacles.size() + k, std::move(corners), center, half, angle));
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  g.lo = Vec2(inf, inf);
  g.hi = Vec2(-inf, -inf);
  for (const StaticPrimitive& p : g.primitives) {
    g.lo = g.lo.cwiseMin(p.lo);
    g.hi = g.hi.cwiseMax(p.hi);
  }
  return g;
}

}  // namespace depbench::sim
