#include "sim/internal/world_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <cstdint>
#include <string>

namespace depbench::sim::internal {
namespace {

b2Vec2 ToB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

using planners::Cross;

}  // namespace

std::vector<ObstacleShape> MakeObstacleShapes(const StaticGeometry& geometry) {
  std::vector<ObstacleShape> shapes;
  shapes.reserve(geometry.primitives.size());
  for (const StaticPrimitive& p : geometry.primitives) {
    ObstacleShape shape;
    if (p.kind == StaticPrimitive::Kind::kCircle) {
      shape.is_circle = true;
      shape.circle.m_p = ToB2(p.center);
      shape.circle.m_radius = static_cast<float>(p.radius);
    } else if (p.is_rectangle) {
      // From centre, half extents and angle, as Box2D rotates its own box (the corners in
      // `points` are the same rectangle to double rounding).
      shape.polygon.SetAsBox(static_cast<float>(p.half_size.x()), static_cast<float>(p.half_size.y()),
                             ToB2(p.box_center), static_cast<float>(p.angle));
    } else {
      const std::string where = "world.obstacles[" + std::to_string(p.obstacle) + "]";
      shape.polygon = MakePolygonShape(p.points, where.c_str());
    }
    shapes.push_back(shape);
  }
  return shapes;
}

void AddObstacleFixtures(b2Body* ground, const std::vector<ObstacleShape>& shapes, float friction) {
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    b2FixtureDef def;
    def.friction = friction;
    def.userData.pointer = static_cast<std::uintptr_t>(i + 1);
    b2CircleShape skinned;
    if (shapes[i].is_circle) {
      skinned = shapes[i].circle;
      skinned.m_radius = shapes[i].circle.m_radius + kCircleSkin;
      def.shape = &skinned;
    } else {
      def.shape = &shapes[i].polygon;
    }
    ground->CreateFixture(&def);
  }
}

std::vector<ObstacleShape> AddObstacles(b2Body* ground, const WorldConfig& world) {
  std::vector<ObstacleShape> shapes = MakeObstacleShapes(BuildStaticGeometry(world));
  AddObstacleFixtures(ground, shapes, static_cast<float>(world.obstacle_friction));
  return shapes;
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

b2Body* AddRobotBody(b2World* world, const Scenario& s) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = b2Vec2(static_cast<float>(s.start.x), static_cast<float>(s.start.y));
  def.angle = static_cast<float>(s.start.theta);
  def.allowSleep = false;
  b2Body* robot = world->CreateBody(&def);
  const std::vector<Vec2> core = InsetConvex(BodyPolygon(s.robot), kBodyInset);
  const b2PolygonShape core_shape = MakePolygonShape(core, "robot.body_polygon (less 2 cm of skin)");
  b2FixtureDef fixture;
  fixture.shape = &core_shape;
  fixture.density = static_cast<float>(s.robot.mass / SignedArea(core));
  fixture.friction = static_cast<float>(s.world.obstacle_friction);
  robot->CreateFixture(&fixture);
  return robot;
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
