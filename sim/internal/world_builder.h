// Turns the scenario's obstacles and the robot's body into Box2D fixtures.
#pragma once

#include <vector>

#include <box2d/box2d.h>

#include "sim/scenario.h"
#include "sim/static_geometry.h"

namespace depbench::sim::internal {

/// Twice Box2D's polygon skin (b2_polygonRadius = 0.01 m): the robot's fixture is the body
/// polygon moved inward by this much, so that its skin plus an obstacle polygon's skin meet
/// exactly where the body polygon meets the obstacle (see docs/simulator.md, "Contacts").
inline constexpr double kBodyInset = 2.0 * static_cast<double>(b2_polygonRadius);

/// Box2D gives polygons a skin of b2_polygonRadius and circles none; a circle obstacle's
/// fixture is therefore grown by this much, metres, so that the robot's skin meets it where
/// the body polygon meets the true circle (contact at true distance 0, as for polygons).
inline constexpr float kCircleSkin = b2_polygonRadius;

/// One static primitive exactly as the world holds it (Box2D's floats): the fixture's
/// polygon, or the circle with its true radius (its fixture is kCircleSkin larger). The
/// casters and the clearance read these, never a fixture's skinned circle.
struct ObstacleShape {
  bool is_circle = false;
  b2PolygonShape polygon;
  b2CircleShape circle;
};

/// The Box2D shapes of `geometry`'s primitives, in its order. Throws std::invalid_argument
/// naming the obstacle when Box2D could not represent a polygon faithfully.
std::vector<ObstacleShape> MakeObstacleShapes(const StaticGeometry& geometry);

/// Adds one static fixture per shape to `ground`, in order (circles grown by kCircleSkin);
/// each fixture's user data pointer is its shape's index + 1.
void AddObstacleFixtures(b2Body* ground, const std::vector<ObstacleShape>& shapes, float friction);

/// The shape a static fixture added by AddObstacleFixtures stands for.
inline const ObstacleShape& ShapeOf(const b2Fixture& fixture, const std::vector<ObstacleShape>& shapes) {
  // Box2D 2.4.1 has no const GetUserData(); nothing is written.
  return shapes[const_cast<b2Fixture&>(fixture).GetUserData().pointer - 1];
}

/// True for a fixture AddObstacleFixtures added (it has a shape index).
inline bool IsObstacleFixture(const b2Fixture& fixture) {
  return const_cast<b2Fixture&>(fixture).GetUserData().pointer != 0;
}

/// BuildStaticGeometry, MakeObstacleShapes and AddObstacleFixtures with the world's friction:
/// returns the shapes.
std::vector<ObstacleShape> AddObstacles(b2Body* ground, const WorldConfig& world);

/// `points` (convex) returned counter-clockwise and moved inward by `inset` metres: each
/// edge moves `inset` along its inward normal, each vertex to where its two edges meet.
std::vector<Vec2> InsetConvex(const std::vector<Vec2>& points, double inset);

/// A Box2D polygon from 3..8 convex points; throws std::invalid_argument with `what` in
/// the message when Box2D could not represent it faithfully.
b2PolygonShape MakePolygonShape(const std::vector<Vec2>& points, const char* what);

/// The robot's body in `world`: dynamic, never sleeping, at the scenario's start pose, with
/// one fixture, the body polygon moved inward by kBodyInset (its skin makes up the rest), of
/// the robot's mass and with the world's obstacle friction. The simulator sets its own mass
/// data afterwards. Throws std::invalid_argument as MakePolygonShape.
b2Body* AddRobotBody(b2World* world, const Scenario& scenario);

/// Mass properties of the robot: total mass (kg), centre of mass in the robot frame (m)
/// and yaw inertia about the centre of mass (kg m^2).
struct MassProperties {
  double mass = 0.0;
  Vec2 center = Vec2::Zero();
  double inertia = 0.0;
};

/// The centre of mass follows from the static loads: drive_load_fraction on the axle at
/// x = 0, the rest shared equally by the two castors, so x_c = (1 - f)/2 (x_front + x_rear).
/// The inertia is that of a uniform plate of the body polygon about its own centroid (the
/// radius of gyration of the frame; a battery near the axle moves the centre of mass more
/// than it changes the spread).
MassProperties RobotMassProperties(const RobotConfig& robot);

}  // namespace depbench::sim::internal
