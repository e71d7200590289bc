// Turns the scenario's obstacles and the robot's body into Box2D fixtures.
#pragma once

#include <vector>

#include <box2d/box2d.h>

#include "sim/scenario.h"

namespace depbench::sim::internal {

/// Twice Box2D's polygon skin (b2_polygonRadius = 0.01 m): the robot's fixture is the body
/// polygon moved inward by this much, so that its skin plus an obstacle polygon's skin meet
/// exactly where the body polygon meets the obstacle (see docs/simulator.md, "Contacts").
inline constexpr double kBodyInset = 2.0 * static_cast<double>(b2_polygonRadius);

/// Adds one static fixture per box, circle, polygon and wall segment (plus a joint filler
/// at each wall corner) to `ground`. Throws std::invalid_argument naming the obstacle when
/// its geometry cannot be built (degenerate, not convex, more than 8 vertices): Scenario
/// validation should have refused it first.
void AddObstacles(b2Body* ground, const WorldConfig& world);

/// Signed area of a polygon, m^2 (positive when counter-clockwise).
double SignedArea(const std::vector<Vec2>& points);

/// True when the polygon is strictly convex with no two vertices closer than `min_edge`
/// metres, in either winding.
bool IsConvex(const std::vector<Vec2>& points, double min_edge);

/// `points` (convex) returned counter-clockwise and moved inward by `inset` metres: each
/// edge moves `inset` along its inward normal, each vertex to where its two edges meet.
std::vector<Vec2> InsetConvex(const std::vector<Vec2>& points, double inset);

/// A Box2D polygon from 3..8 convex points; throws std::invalid_argument with `what` in
/// the message when Box2D could not represent it faithfully.
b2PolygonShape MakePolygonShape(const std::vector<Vec2>& points, const char* what);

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
