// The static obstacles as the exact primitives the world is made of: convex polygons and
// circles in the world frame, built once from a WorldConfig. The physics (Box2D fixtures),
// the scenario validator, the LiDAR casters and the shortest-path metric all read this one
// model, so they cannot disagree about where an obstacle is (docs/simulator.md, "World").
#pragma once

#include <cstddef>
#include <vector>

#include "sim/scenario.h"

namespace depbench::sim {

/// One convex piece of an obstacle, world frame.
struct StaticPrimitive {
  enum class Kind {
    kPolygon,  // `points`: a convex polygon, counter-clockwise
    kCircle,   // `center`, `radius`
  };
  Kind kind = Kind::kPolygon;
  /// Index of the static obstacle this piece belongs to (StaticObstacles order).
  std::size_t obstacle = 0;
  /// kPolygon: 3 to 8 vertices, metres, counter-clockwise.
  std::vector<Vec2> points;
  /// kCircle: centre, metres.
  Vec2 center = Vec2::Zero();
  /// kCircle: radius, metres.
  double radius = 0.0;
  /// A rectangle (a box, a wall segment) also has its centre, half extents (metres) and
  /// rotation (rad): Box2D builds it from these (b2PolygonShape::SetAsBox), the other users
  /// take `points`. Both describe the same rectangle; `box_center` is unused otherwise.
  bool is_rectangle = false;
  Vec2 box_center = Vec2::Zero();
  Vec2 half_size = Vec2::Zero();
  double angle = 0.0;
  /// Axis-aligned bounding box, metres.
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
};

/// Every obstacle of a world as primitives, in obstacle order:
/// - Box: one rectangle.
/// - Circle: one circle.
/// - Polygon: one polygon (the given vertices, made counter-clockwise).
/// - Wall (polyline, thickness t): one rectangle per segment, t wide, centred on the
///   segment, with flat ends at the points; then, at each joint where the line turns, a
///   filler that closes the outer side of the corner: the mitre (quad: joint, both outer
///   corners, the mitre point) up to a 90 degree turn, the bevel (triangle) beyond, and a
///   disc of radius t/2 on the joint when the filler's shortest edge would be under 1 cm.
///   A closed polyline (last point on the first) also gets a filler at its start.
/// - The map (`world.map`): one rectangle per merged cell rectangle, after the obstacles
///   (`obstacle` counts on from world.obstacles.size(); StaticObstacleName names it).
struct StaticGeometry {
  std::vector<StaticPrimitive> primitives;
  /// Bounding box of all primitives, metres; lo > hi when there are none.
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
};

/// The primitives of `world`. Throws std::invalid_argument naming `world.obstacles[i]` when
/// an obstacle cannot be built (a wall of fewer than 2 points or a zero-length segment, a
/// non-positive size or radius, a polygon that is not convex, has vertices under 1 cm apart
/// or more than 8 of them): Scenario::Validate refuses all of these first with the file
/// position; the throw is the backstop for worlds built in code.
StaticGeometry BuildStaticGeometry(const WorldConfig& world);

/// Shortest polygon edge the world is built from, metres. Box2D welds vertices closer than
/// 2.5 mm (half its linear slop) and may then build a different polygon without a word;
/// 1 cm keeps a margin of four.
inline constexpr double kMinPolygonEdge = 0.01;

/// Signed area of a polygon, m^2 (positive when counter-clockwise).
double SignedArea(const std::vector<Vec2>& points);

/// Largest signed distance of `p` outside the edges of the convex counter-clockwise polygon
/// `poly`, metres: <= 0 when `p` is inside it or on its boundary.
double ConvexSeparation(const std::vector<Vec2>& poly, const Vec2& p);

/// Gap between two convex counter-clockwise polygons, metres: their distance when they are
/// apart; when they touch or overlap, the largest separation along an edge normal of either
/// (<= 0, the separating-axis test).
double ConvexGap(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

/// Gap between a convex counter-clockwise polygon and the disc of `radius` at `centre`,
/// metres: their distance when apart, <= 0 when they touch or overlap.
double ConvexCircleGap(const std::vector<Vec2>& poly, const Vec2& centre, double radius);

/// True when the polygon is strictly convex with no two vertices closer than `min_edge`
/// metres, in either winding.
bool IsConvex(const std::vector<Vec2>& points, double min_edge);

}  // namespace depbench::sim
