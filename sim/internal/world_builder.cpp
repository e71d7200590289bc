#include "sim/internal/world_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace depbench::sim::internal {
namespace {

// Shortest polygon edge we hand to Box2D, metres. b2PolygonShape::Set welds vertices
// closer than 0.5 * b2_linearSlop (2.5 mm) and then may drop to a wrong shape without a
// word in a release build; 1 cm keeps a margin of four.
constexpr double kMinPolygonEdge = 0.01;
// Wall segments shorter than this are refused, metres (a zero-length segment has no heading).
constexpr double kMinSegment = 1e-6;

b2Vec2 ToB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string Where(std::size_t index) { return "world.obstacles[" + std::to_string(index) + "]"; }

void AddPolygonFixture(b2Body* ground, const b2PolygonShape& shape, float friction) {
  b2FixtureDef def;
  def.shape = &shape;
  def.friction = friction;
  ground->CreateFixture(&def);
}

void AddCircleFixture(b2Body* ground, const Vec2& center, double radius, float friction) {
  b2CircleShape shape;
  shape.m_p = ToB2(center);
  shape.m_radius = static_cast<float>(radius);
  b2FixtureDef def;
  def.shape = &shape;
  def.friction = friction;
  ground->CreateFixture(&def);
}

// Closes the outer side of the corner at joint `p` between a segment along unit `d1` and
// the next along unit `d2` (both boxes already cover the inner side). Up to a 90 degree
// turn the corner is mitred (sharp, as a built wall); beyond, bevelled, so a hairpin does
// not grow a long spike. When the filler would be too small for a Box2D polygon, a disc of
// the wall's half-thickness fills it instead: for such small turns the disc and the mitre
// differ by under h (1/cos(phi/2) - 1) < 0.2 mm at h = 5 cm.
void AddJoint(b2Body* ground, const Vec2& p, const Vec2& d1, const Vec2& d2, double h,
              float friction, const std::string& where) {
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
    AddCircleFixture(ground, p, h, friction);
    return;
  }
  AddPolygonFixture(ground, MakePolygonShape(filler, where.c_str()), friction);
}

void AddWall(b2Body* ground, const Wall& wall, float friction, const std::string& where) {
  const std::size_t n = wall.points.size();
  if (n < 2) throw std::invalid_argument(where + ": a wall needs at least 2 points");
  if (!(wall.thickness > 0.0) || !std::isfinite(wall.thickness)) {
    throw std::invalid_argument(where + ".thickness: must be a positive number of metres");
  }
  const double h = 0.5 * wall.thickness;
  std::vector<Vec2> dirs;
  dirs.reserve(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2 d = wall.points[i + 1] - wall.points[i];
    const double len = d.norm();
    if (!(len >= kMinSegment)) {
      throw std::invalid_argument(where + ".points[" + std::to_string(i + 1) +
                                  "]: repeats the previous point (zero-length segment)");
    }
    const Vec2 c = 0.5 * (wall.points[i] + wall.points[i + 1]);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * len), static_cast<float>(h), ToB2(c),
                 static_cast<float>(std::atan2(d.y(), d.x())));
    AddPolygonFixture(ground, box, friction);
    dirs.push_back(d / len);
  }
  for (std::size_t j = 1; j + 1 < n; ++j) {
    AddJoint(ground, wall.points[j], dirs[j - 1], dirs[j], h, friction, where);
  }
  // A closed polyline (last point on the first) also has a corner at its start.
  if (n >= 4 && (wall.points.front() - wall.points.back()).norm() < kMinSegment) {
    AddJoint(ground, wall.points.front(), dirs.back(), dirs.front(), h, friction, where);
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

std::vector<Vec2> InsetConvex(const std::vector<Vec2>& points, double inset) {
  std::vector<Vec2> ccw = points;
  if (SignedArea(ccw) < 0.0) std::reverse(ccw.begin(), ccw.end());
  const std::size_t n = ccw.size();
  std::vector<Vec2> out(n);
  auto inward = [](const Vec2& e) { return Vec2(-e.y(), e.x()).normalized(); };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 n1 = inward(ccw[i] - ccw[(i + n - 1) % n]);
    const Vec2 n2 = inward(ccw[(i + 1) % n] - ccw[i]);
    // The point at distance `inset` from both edge lines: along n1 + n2, scaled so that
    // its projection on either normal is `inset`.
    out[i] = ccw[i] + inset * (n1 + n2) / (1.0 + n1.dot(n2));
  }
  return out;
}

b2PolygonShape MakePolygonShape(const std::vector<Vec2>& points, const char* what) {
  const int n = static_cast<int>(points.size());
  if (n < 3 || n > b2_maxPolygonVertices) {
    throw std::invalid_argument(std::string(what) + ": a polygon needs 3 to " +
                                std::to_string(b2_maxPolygonVertices) + " points, got " +
                                std::to_string(n));
  }
  if (!IsConvex(points, 2.0 * static_cast<double>(b2_linearSlop))) {
    throw std::invalid_argument(std::string(what) +
                                ": the polygon is not convex (or has vertices under 1 cm apart)");
  }
  b2Vec2 v[b2_maxPolygonVertices];
  for (int i = 0; i < n; ++i) v[i] = ToB2(points[i]);
  b2PolygonShape shape;
  shape.Set(v, n);
  return shape;
}

void AddObstacles(b2Body* ground, const WorldConfig& world) {
  const float friction = static_cast<float>(world.obstacle_friction);
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& o = world.obstacles[i];
    const std::string where = Where(i);
    if (const auto* wall = std::get_if<Wall>(&o)) {
      AddWall(ground, *wall, friction, where);
    } else if (const auto* box = std::get_if<Box>(&o)) {
      if (!(box->size.x() > 0.0) || !(box->size.y() > 0.0)) {
        throw std::invalid_argument(where + ".size: both extents must be positive metres");
      }
      b2PolygonShape shape;
      shape.SetAsBox(static_cast<float>(0.5 * box->size.x()), static_cast<float>(0.5 * box->size.y()),
                     ToB2(box->center), static_cast<float>(box->angle));
      AddPolygonFixture(ground, shape, friction);
    } else if (const auto* circle = std::get_if<Circle>(&o)) {
      if (!(circle->radius > 0.0)) {
        throw std::invalid_argument(where + ".radius: must be positive metres");
      }
      AddCircleFixture(ground, circle->center, circle->radius, friction);
    } else if (const auto* poly = std::get_if<Polygon>(&o)) {
      AddPolygonFixture(ground, MakePolygonShape(poly->points, where.c_str()), friction);
    }
  }
}

MassProperties RobotMassProperties(const RobotConfig& robot) {
  MassProperties mp;
  mp.mass = robot.mass;
  const double castor_share = 0.5 * (1.0 - robot.drive_load_fraction);
  mp.center = Vec2(castor_share * (robot.castor_front_x + robot.castor_rear_x), 0.0);
  std::vector<Vec2> poly = BodyPolygon(robot);
  if (SignedArea(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  // Polygon area, centroid and polar second moment about the origin (the usual sums over
  // the triangles (0, p_i, p_i+1)).
  double area = 0.0, j_origin = 0.0;
  Vec2 first_moment = Vec2::Zero();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const double c = Cross(a, b);
    area += 0.5 * c;
    first_moment += (a + b) * (c / 6.0);
    j_origin += c * (a.squaredNorm() + a.dot(b) + b.squaredNorm()) / 12.0;
  }
  const Vec2 centroid = first_moment / area;
  mp.inertia = robot.mass / area * (j_origin - area * centroid.squaredNorm());
  return mp;
}

}  // namespace depbench::sim::internal
