// Scenario::Validate: every range (from the key table) and the geometry. Each message starts
// with the key path it is about, so the loader can prefix the file position of that key.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "planners/error.h"
#include "planners/registry.h"
#include "sim/internal/mover_keys.h"
#include "sim/internal/scenario_keys.h"
#include "sim/internal/world_builder.h"
#include "sim/scenario.h"
#include "sim/static_geometry.h"
#include "sim/strict_yaml.h"

namespace depbench::sim {
namespace {

using Poly = std::vector<Vec2>;

constexpr double kPi = 3.14159265358979323846;
// Polygons: vertices at least kMinPolygonEdge (sim/static_geometry.h, 0.01 m) apart, the
// edge the world is built with; Box2D would weld closer ones and drop collinear ones, so such
// a polygon would not be the one written in the file: refuse it instead.
// Wall segments: shorter than the slop a segment has no meaningful heading.
constexpr double kMinWallSegment = static_cast<double>(b2_linearSlop);  // 0.005 m
constexpr double kMinArea = 1e-9;  // m^2
// The robot's fixture is inset by both skins (internal::kBodyInset), so Box2D reports a
// contact where the body polygon itself meets an obstacle. Closer than Box2D's linear slop
// (its own contact tolerance) the run would begin in or at contact.
constexpr double kMinStartClearance = static_cast<double>(b2_linearSlop);  // 0.005 m

std::string Num(double v) { return internal::FormatNumber(v); }

std::string Fmt3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string Idx(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

using planners::Cross;
using planners::Fail;

bool CheckFinite(const Vec2& v, const std::string& path, std::string* error) {
  if (planners::IsFinite(v)) return true;
  return Fail(error, path + ": must be a finite point [x, y] in m, got [" + Num(v.x()) + ", " +
                         Num(v.y()) + "]");
}

/// Convex, 3..8 vertices, vertices apart, not degenerate, simple; either winding unless
/// `require_ccw`.
bool CheckConvexPolygon(const Poly& p, const std::string& path, bool require_ccw,
                        std::string* error) {
  if (p.size() < 3 || p.size() > 8) {
    return Fail(error, path + ": a polygon needs 3 to 8 vertices (Box2D's limit), got " +
                           std::to_string(p.size()));
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!CheckFinite(p[i], Idx(path, i), error)) return false;
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t j = (i + 1) % p.size();
    const double d = (p[j] - p[i]).norm();
    if (d < kMinPolygonEdge) {
      return Fail(error, Idx(path, j) + ": vertex is " + Fmt3(d) + " m from vertex " +
                             std::to_string(i) + " (allowed: at least 0.01 m apart)");
    }
  }
  const double area = SignedArea(p);
  if (std::abs(area) <= kMinArea) {
    return Fail(error, path + ": degenerate polygon, area " + Num(std::abs(area)) +
                           " m^2 (allowed: area > 1e-9 m^2)");
  }
  const double sign = area > 0.0 ? 1.0 : -1.0;
  double turning = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 e1 = p[(i + 1) % p.size()] - p[i];
    const Vec2 e2 = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
    const double c = Cross(e1, e2);
    if (sign * c <= 1e-12 * e1.norm() * e2.norm()) {
      return Fail(error, Idx(path, (i + 1) % p.size()) +
                             ": polygon is not strictly convex at this vertex (allowed: convex, "
                             "no three consecutive vertices on a line)");
    }
    turning += std::atan2(c, e1.dot(e2));
  }
  if (std::abs(turning) > 3.0 * kPi) {  // a convex simple polygon turns by exactly 2 pi
    return Fail(error, path + ": polygon crosses itself (allowed: a simple convex polygon)");
  }
  if (require_ccw && area < 0.0) {
    return Fail(error, path + ": vertices must be counter-clockwise, got clockwise");
  }
  return true;
}

bool CheckObstacle(const Obstacle& o, const std::string& path, std::string* error) {
  if (const auto* w = std::get_if<Wall>(&o)) {
    if (w->points.size() < 2) {
      return Fail(error, path + ".points: a wall needs at least 2 points, got " +
                             std::to_string(w->points.size()));
    }
    for (std::size_t i = 0; i < w->points.size(); ++i) {
      if (!CheckFinite(w->points[i], Idx(path + ".points", i), error)) return false;
    }
    for (std::size_t i = 1; i < w->points.size(); ++i) {
      const double len = (w->points[i] - w->points[i - 1]).norm();
      if (len < kMinWallSegment) {
        return Fail(error, Idx(path + ".points", i) + ": zero-length wall segment, " + Fmt3(len) +
                               " m from point " + std::to_string(i - 1) +
                               " (allowed: segments at least 0.005 m long)");
      }
    }
    if (!std::isfinite(w->thickness) || !(w->thickness > 0.0) || w->thickness > 100.0) {
      return Fail(error, path + ".thickness: must be a number in (0, 100] m, got " +
                             Num(w->thickness));
    }
  } else if (const auto* b = std::get_if<Box>(&o)) {
    if (!CheckFinite(b->center, path + ".center", error)) return false;
    if (!planners::IsFinite(b->size) || !(b->size.x() > 0.0) || !(b->size.y() > 0.0)) {
      return Fail(error, path + ".size: must be two finite sizes > 0 m [sx, sy], got [" +
                             Num(b->size.x()) + ", " + Num(b->size.y()) + "]");
    }
    if (!std::isfinite(b->angle)) {
      return Fail(error, path + ".angle: must be a finite number (rad), got " + Num(b->angle));
    }
  } else if (const auto* c = std::get_if<Circle>(&o)) {
    if (!CheckFinite(c->center, path + ".center", error)) return false;
    if (!std::isfinite(c->radius) || !(c->radius > 0.0)) {
      return Fail(error, path + ".radius: must be a number > 0 m, got " + Num(c->radius));
    }
  } else if (const auto* p = std::get_if<Polygon>(&o)) {
    return CheckConvexPolygon(p->points, path + ".points", false, error);
  }
  return true;
}

/// Smallest gap between the placed body (CCW) and primitive `p` (<= 0: overlap).
double BodyGap(const Poly& body, const StaticPrimitive& p) {
  if (p.kind == StaticPrimitive::Kind::kCircle) return ConvexCircleGap(body, p.center, p.radius);
  return ConvexGap(body, p.points);
}

bool PointInside(const Vec2& q, const StaticPrimitive& p) {
  if (p.kind == StaticPrimitive::Kind::kCircle) return (q - p.center).norm() < p.radius;
  return ConvexSeparation(p.points, q) < 0.0;
}

bool CheckInside(const Pose2& pose, const char* key, const std::pair<Vec2, Vec2>& bounds,
                 std::string* error) {
  const Vec2& lo = bounds.first;
  const Vec2& hi = bounds.second;
  if (pose.x >= lo.x() && pose.x <= hi.x() && pose.y >= lo.y() && pose.y <= hi.y()) return true;
  return Fail(error, std::string(key) + ": (" + Num(pose.x) + ", " + Num(pose.y) +
                         ") lies outside the world (allowed: x in [" + Num(lo.x()) + ", " +
                         Num(hi.x()) + "], y in [" + Num(lo.y()) + ", " + Num(hi.y()) +
                         "], world.bounds or the obstacles' extent)");
}

}  // namespace

namespace internal {

bool CheckPlannerParam(const std::string& name, const std::string& key,
                       planners::ParamValue* value, std::string* error) {
  const std::string path = "planners." + name;
  std::string why;
  std::unique_ptr<planners::PlannerConfig> config = planners::DefaultConfig(name, &why);
  if (!config) return internal::CheckPlannerName(name, path, error);
  if (!config->Set(key, *value, &why)) return Fail(error, path + "." + key + ": " + why);
  *value = config->Get(static_cast<std::size_t>(config->FindField(key)));
  return true;
}

bool CheckPlannerParams(const std::string& name, const planners::ParamMap& params,
                        std::string* error) {
  const std::string path = "planners." + name;
  if (!internal::CheckPlannerName(name, path, error)) return false;
  std::string why;
  std::unique_ptr<planners::PlannerConfig> config = planners::DefaultConfig(name, &why);
  if (!config) return Fail(error, path + ": " + why);
  for (const auto& [key, value] : params) {
    if (!config->Set(key, value, &why)) return Fail(error, path + "." + key + ": " + why);
  }
  // Validate's messages start with the field's name: "align_angle: must be ...".
  if (!config->Validate(&why)) return Fail(error, path + "." + why);
  return true;
}

}  // namespace internal

bool Scenario::Validate(std::string* error) const {
  for (const internal::Field& f : internal::Fields()) {
    if (!internal::CheckField(f, *this, error)) return false;
  }
  if (!name.empty() && !yaml::SafeName(name)) {
    return Fail(error, "name: must be 1 to 100 of A-Z a-z 0-9 _ . - and not '.' or '..' (it "
                       "names output folders), got '" + name + "'");
  }

  // Keys that depend on each other.
  if (!(lidar.range_max > lidar.range_min)) {
    return Fail(error, "lidar.range_max: must be greater than lidar.range_min (" +
                           Num(lidar.range_min) + " m), got " + Num(lidar.range_max));
  }
  if (lidar.angle_min.has_value() != lidar.angle_max.has_value()) {
    return Fail(error, std::string(lidar.angle_min ? "lidar.angle_max" : "lidar.angle_min") +
                           ": missing (a field of view needs both angle_min and angle_max)");
  }
  if (lidar.angle_min) {
    if (!(*lidar.angle_max > *lidar.angle_min)) {
      return Fail(error, "lidar.angle_max: must be greater than lidar.angle_min (" +
                             Num(*lidar.angle_min) + " rad), got " + Num(*lidar.angle_max));
    }
    if (lidar.beams < 2) {
      return Fail(error, "lidar.beams: must be at least 2 with a field of view (the first and "
                         "last beam on its limits), got " + std::to_string(lidar.beams));
    }
  }
  const double physics_hz = 1.0 / physics.dt;
  if (controller.rate_hz * physics.dt > 1.0 + 1e-9) {
    return Fail(error, "controller.rate_hz: must be at most the physics rate 1/physics.dt = " +
                           Num(physics_hz) + " Hz, got " + Num(controller.rate_hz));
  }
  if (odometry.rate_hz * physics.dt > 1.0 + 1e-9) {
    return Fail(error, "odometry.rate_hz: must be at most the physics rate 1/physics.dt = " +
                           Num(physics_hz) + " Hz, got " + Num(odometry.rate_hz));
  }
  if (!(robot.geometry.front + robot.geometry.rear >= 0.1)) {
    return Fail(error, "robot.front: the body length front + rear must be at least 0.1 m (as "
                       "robot.width, the sizes Box2D is tuned for in a moving body), got " +
                           Num(robot.geometry.front + robot.geometry.rear));
  }
  if (controller.v_com > robot.wheel_max_speed) {
    return Fail(error, "controller.v_com: must be at most robot.wheel_max_speed (" +
                           Num(robot.wheel_max_speed) + " rad/s), got " + Num(controller.v_com));
  }
  std::string why;
  if (!controller.Validate(&why)) {
    // PdConfig says "controller.kp must be ..."; keep the key path first, then a colon.
    const std::size_t space = why.find(' ');
    if (space != std::string::npos && why.compare(0, 11, "controller.") == 0 &&
        why[space - 1] != ':') {
      why.insert(space, ":");
    }
    return Fail(error, why);
  }

  // World.
  if (!internal::CheckWorldExtents(*this, error)) return false;
  if (world.bounds) {
    const auto& [lo, hi] = *world.bounds;
    if (!CheckFinite(lo, "world.bounds.min", error)) return false;
    if (!CheckFinite(hi, "world.bounds.max", error)) return false;
    if (!(lo.x() < hi.x()) || !(lo.y() < hi.y())) {
      return Fail(error, "world.bounds: min must be below max in x and in y, got min [" +
                             Num(lo.x()) + ", " + Num(lo.y()) + "], max [" + Num(hi.x()) + ", " +
                             Num(hi.y()) + "]");
    }
  }
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    if (!CheckObstacle(world.obstacles[i], Idx("world.obstacles", i), error)) return false;
  }
  if (view) {
    const auto& [lo, hi] = *view;
    for (const auto& [p, key] : {std::make_pair(lo, "plot.view.min"), std::make_pair(hi, "plot.view.max")}) {
      if (!CheckFinite(p, key, error)) return false;
      if (!(std::abs(p.x()) <= internal::kMaxWorldCoordinate) ||
          !(std::abs(p.y()) <= internal::kMaxWorldCoordinate)) {
        return Fail(error, std::string(key) + ": must be in [-1000, 1000] m (the world extent), got [" +
                               Num(p.x()) + ", " + Num(p.y()) + "]");
      }
    }
    if (!(lo.x() < hi.x()) || !(lo.y() < hi.y())) {
      return Fail(error, "plot.view: min must be below max in x and in y, got min [" + Num(lo.x()) +
                             ", " + Num(lo.y()) + "], max [" + Num(hi.x()) + ", " + Num(hi.y()) + "]");
    }
  }
  if (world.map) {
    if (!world.map->config.Validate(error)) return false;
    for (const Vec2& c : world.map->Corners()) {
      if (!(std::abs(c.x()) <= internal::kMaxWorldCoordinate) ||
          !(std::abs(c.y()) <= internal::kMaxWorldCoordinate)) {
        return Fail(error, "world.map: the map's corner (" + Num(c.x()) + ", " + Num(c.y()) +
                               ") lies outside [-1000, 1000] m (the world extent; allowed: a "
                               "smaller map, a coarser resolution or another origin)");
      }
    }
  }
  if (!robot.body_polygon.empty() &&
      !CheckConvexPolygon(robot.body_polygon, "robot.body_polygon", true, error)) {
    return false;
  }
  {
    // The fixture is the body moved inward by both skins; it must still be a polygon.
    const Poly inset = internal::InsetConvex(BodyPolygon(robot), internal::kBodyInset);
    if (!IsConvex(inset, kMinPolygonEdge) || SignedArea(inset) <= kMinArea) {
      return Fail(error, std::string(robot.body_polygon.empty() ? "robot" : "robot.body_polygon") +
                             ": the body is too small or too sharp for Box2D: moved inward by "
                             "0.02 m (its contact skins) it is no longer a convex polygon with "
                             "edges of 0.01 m (allowed: a larger or blunter body)");
    }
  }
  if (!internal::CheckBodyAndShapes(*this, error)) return false;
  for (const auto& [planner_name, params] : planner_params) {
    if (!internal::CheckPlannerParams(planner_name, params, error)) return false;
  }

  // Start and goal.
  const auto bounds = WorldBounds(*this);
  if (!CheckInside(start, "start", bounds, error)) return false;
  if (!CheckInside(goal, "goal", bounds, error)) return false;
  StaticGeometry geometry;
  try {
    geometry = BuildStaticGeometry(world);
  } catch (const std::invalid_argument& e) {
    return Fail(error, e.what());  // the message starts with the obstacle's key path
  }
  Poly body;
  for (const Vec2& p : BodyPolygon(robot)) body.push_back(planners::ToParent(start, p));
  if (SignedArea(body) < 0.0) std::reverse(body.begin(), body.end());
  const std::size_t count = StaticObstacleCount(world);
  std::vector<double> gaps(count, std::numeric_limits<double>::infinity());
  std::vector<bool> holds_goal(count, false);
  for (const StaticPrimitive& p : geometry.primitives) {
    gaps[p.obstacle] = std::min(gaps[p.obstacle], BodyGap(body, p));
    holds_goal[p.obstacle] = holds_goal[p.obstacle] || PointInside(goal.position(), p);
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double gap = gaps[i];
    if (gap <= 0.0) {
      return Fail(error, StaticObstacleName(world, i) +
                             ": overlaps the robot at the start pose (allowed: at least 0.005 m "
                             "clearance)");
    }
    if (gap < kMinStartClearance) {
      return Fail(error, StaticObstacleName(world, i) + ": is " + Fmt3(gap) +
                             " m from the robot at the start pose (allowed: at least 0.005 m, "
                             "Box2D's contact tolerance)");
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (holds_goal[i]) {
      return Fail(error, "goal: (" + Num(goal.x) + ", " + Num(goal.y) + ") lies inside " +
                             StaticObstacleName(world, i) + " (allowed: a point in free space)");
    }
  }
  return internal::CheckMovers(*this, error);
}

}  // namespace depbench::sim
