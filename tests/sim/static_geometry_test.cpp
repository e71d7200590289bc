// The one model of the static obstacles (sim/static_geometry.h): hand-computed primitives,
// and the validator, the shortest-path metric and the physics reading the same pieces.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "report/shortest_path.h"
#include "sim/simulation.h"
#include "sim/static_geometry.h"
#include "tests/sim/sim_test_util.h"

namespace depbench::sim {
namespace {

using Kind = StaticPrimitive::Kind;

void ExpectPoint(const Vec2& p, double x, double y) {
  EXPECT_NEAR(p.x(), x, 1e-12);
  EXPECT_NEAR(p.y(), y, 1e-12);
}

TEST(StaticGeometry, BoxIsItsRotatedCornersCounterClockwise) {
  WorldConfig w;
  w.obstacles.push_back(Box{Vec2(1.0, 2.0), Vec2(2.0, 1.0), 0.5 * std::numbers::pi});
  const StaticGeometry g = BuildStaticGeometry(w);
  ASSERT_EQ(g.primitives.size(), 1u);
  const StaticPrimitive& p = g.primitives[0];
  EXPECT_EQ(p.kind, Kind::kPolygon);
  EXPECT_TRUE(p.is_rectangle);
  // Half extents (1, 0.5) turned by 90 degrees: (-hx, -hy) -> (0.5, -1) about the centre.
  ASSERT_EQ(p.points.size(), 4u);
  ExpectPoint(p.points[0], 1.5, 1.0);
  ExpectPoint(p.points[1], 1.5, 3.0);
  ExpectPoint(p.points[2], 0.5, 3.0);
  ExpectPoint(p.points[3], 0.5, 1.0);
  EXPECT_GT(SignedArea(p.points), 0.0);
  EXPECT_NEAR(SignedArea(p.points), 2.0, 1e-12);
  ExpectPoint(p.half_size, 1.0, 0.5);
  ExpectPoint(p.lo, 0.5, 1.0);
  ExpectPoint(p.hi, 1.5, 3.0);
}

TEST(StaticGeometry, ClockwisePolygonIsStoredCounterClockwise) {
  WorldConfig w;
  w.obstacles.push_back(Polygon{{Vec2(0, 0), Vec2(0, 1), Vec2(1, 0)}});
  const StaticGeometry g = BuildStaticGeometry(w);
  const StaticPrimitive& p = g.primitives.at(0);
  EXPECT_NEAR(SignedArea(p.points), 0.5, 1e-12);
  EXPECT_FALSE(p.is_rectangle);
}

TEST(StaticGeometry, WallRightAngleIsTwoRectanglesAndAMitre) {
  // (0, 0) -> (4, 0) -> (4, 3), 0.2 m thick: a left turn of 90 degrees at (4, 0).
  WorldConfig w;
  w.obstacles.push_back(Wall{{Vec2(0, 0), Vec2(4, 0), Vec2(4, 3)}, 0.2});
  const StaticGeometry g = BuildStaticGeometry(w);
  ASSERT_EQ(g.primitives.size(), 3u);
  const StaticPrimitive& first = g.primitives[0];
  EXPECT_TRUE(first.is_rectangle);
  ExpectPoint(first.points[0], 0.0, -0.1);
  ExpectPoint(first.points[2], 4.0, 0.1);
  ExpectPoint(first.box_center, 2.0, 0.0);
  ExpectPoint(first.half_size, 2.0, 0.1);
  EXPECT_NEAR(g.primitives[1].angle, 0.5 * std::numbers::pi, 1e-12);
  // The mitre on the outer (right, lower) side: joint, (4, -0.1), the mitre point
  // (4.1, -0.1) at h / cos(45 deg) = 0.1414 m along the bisector, (4.1, 0).
  const StaticPrimitive& mitre = g.primitives[2];
  EXPECT_FALSE(mitre.is_rectangle);
  ASSERT_EQ(mitre.points.size(), 4u);
  EXPECT_NEAR(SignedArea(mitre.points), 0.01, 1e-12);  // the 0.1 m x 0.1 m square corner
  ExpectPoint(mitre.hi, 4.1, 0.0);
  ExpectPoint(mitre.lo, 4.0, -0.1);
  ExpectPoint(g.lo, -0.0, -0.1);
  ExpectPoint(g.hi, 4.1, 3.0);
}

TEST(StaticGeometry, HairpinIsBevelledAndAShallowTurnGetsADisc) {
  WorldConfig w;
  // A 150 degree turn (bevel, a triangle) and a 1 degree turn (filler edge
  // 0.05 tan(0.5 deg) = 0.44 mm < 1 cm: a disc of the half-thickness).
  const double a = 150.0 * std::numbers::pi / 180.0, b = std::numbers::pi / 180.0;
  w.obstacles.push_back(Wall{{Vec2(0, 0), Vec2(2, 0), Vec2(2 + std::cos(a), std::sin(a))}, 0.1});
  w.obstacles.push_back(Wall{{Vec2(0, 5), Vec2(2, 5), Vec2(4, 5 + 2 * std::tan(b))}, 0.1});
  const StaticGeometry g = BuildStaticGeometry(w);
  ASSERT_EQ(g.primitives.size(), 6u);
  EXPECT_EQ(g.primitives[2].points.size(), 3u);
  EXPECT_EQ(g.primitives[2].obstacle, 0u);
  const StaticPrimitive& disc = g.primitives[5];
  EXPECT_EQ(disc.kind, Kind::kCircle);
  EXPECT_EQ(disc.obstacle, 1u);
  ExpectPoint(disc.center, 2.0, 5.0);
  EXPECT_DOUBLE_EQ(disc.radius, 0.05);
}

TEST(StaticGeometry, ClosedRoomHasAFillerAtEveryCorner) {
  WorldConfig w;
  w.obstacles.push_back(testing::SquareRoom(Vec2(0, 0), 2.0));
  EXPECT_EQ(BuildStaticGeometry(w).primitives.size(), 8u);  // 4 sides + 4 mitres
}

TEST(StaticGeometry, RefusesWhatCannotBeBuiltNamingTheObstacle) {
  WorldConfig w;
  w.obstacles.push_back(Circle{Vec2(0, 0), 0.3});
  w.obstacles.push_back(Wall{{Vec2(1, 1), Vec2(1, 1)}, 0.1});
  try {
    BuildStaticGeometry(w);
    FAIL() << "a zero-length wall segment was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("world.obstacles[1].points[1]"), std::string::npos)
        << e.what();
  }
}

TEST(StaticGeometry, ValidatorMetricAndPhysicsSeeTheSameShallowJoint) {
  // A wall with a 1 degree turn at (3, 1): the joint is a disc of radius 0.05. The robot
  // starts with its left side (y = 0.4) 0.55 m below the wall's centre line: 0.5 m from the
  // wall's lower face. Everyone measures the same 0.5 m.
  Scenario s;
  s.name = "joint";
  s.goal = Pose2{5.0, 0.0, 0.0};
  s.start = Pose2{3.0, 0.05, 0.0};
  s.world.bounds = std::pair{Vec2(-1.0, -2.0), Vec2(7.0, 3.0)};
  s.world.obstacles.push_back(
      Wall{{Vec2(0, 1), Vec2(3, 1), Vec2(6, 1 + 3 * std::tan(std::numbers::pi / 180.0))}, 0.1});
  std::string error;
  EXPECT_TRUE(s.Validate(&error)) << error;
  EXPECT_NEAR(report::FootprintClearance(s, s.start), 0.5, 1e-9);
  EXPECT_NEAR(report::DistanceToObstacles(s, Vec2(3.0, 0.0)), 0.95, 1e-9);
  Simulation sim(s, 1);
  EXPECT_NEAR(sim.Clearance(2.0), 0.5, 1e-4);
  // Moved up to 3 mm from the wall the validator refuses the start (Box2D's 5 mm slop).
  s.start.y = 0.547;
  EXPECT_FALSE(s.Validate(&error));
  EXPECT_NE(error.find("world.obstacles[0]: is 0.003 m from the robot"), std::string::npos)
      << error;
}

// The unit square, counter-clockwise, for the gap tests below.
const std::vector<Vec2> kSquare = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};

TEST(ConvexGap, SeparationIsTheLargestOutsideDistanceOverTheEdges) {
  EXPECT_DOUBLE_EQ(ConvexSeparation(kSquare, Vec2(3.0, 0.5)), 2.0);   // right edge
  EXPECT_DOUBLE_EQ(ConvexSeparation(kSquare, Vec2(3.0, 5.0)), 4.0);   // top edge wins
  EXPECT_DOUBLE_EQ(ConvexSeparation(kSquare, Vec2(0.5, 0.25)), -0.25); // inside: nearest edge
}

TEST(ConvexGap, PolygonsApartTouchingAndOverlapping) {
  // A square shifted 3 right and 4 up: corner (1, 1) to corner (3, 4) is sqrt(2^2 + 3^2).
  std::vector<Vec2> far = kSquare;
  for (Vec2& v : far) v += Vec2(3.0, 4.0);
  EXPECT_NEAR(ConvexGap(kSquare, far), std::sqrt(13.0), 1e-12);
  std::vector<Vec2> beside = kSquare;
  for (Vec2& v : beside) v += Vec2(1.5, 0.0);  // 0.5 m to the right
  EXPECT_NEAR(ConvexGap(kSquare, beside), 0.5, 1e-12);
  std::vector<Vec2> touching = kSquare;
  for (Vec2& v : touching) v += Vec2(1.0, 0.0);
  EXPECT_NEAR(ConvexGap(kSquare, touching), 0.0, 1e-12);
  std::vector<Vec2> overlap = kSquare;
  for (Vec2& v : overlap) v += Vec2(0.75, 0.0);  // 0.25 m deep: separation -0.25
  EXPECT_NEAR(ConvexGap(kSquare, overlap), -0.25, 1e-12);
}

TEST(ConvexGap, CircleApartAndWithItsCentreInside) {
  EXPECT_NEAR(ConvexCircleGap(kSquare, Vec2(3.0, 0.5), 0.5), 1.5, 1e-12);  // 2 - 0.5
  // Beyond the corner (1, 1): sqrt(3^2 + 4^2) - 1 = 4.
  EXPECT_NEAR(ConvexCircleGap(kSquare, Vec2(4.0, 5.0), 1.0), 4.0, 1e-12);
  // Centre 0.25 inside the bottom edge: -0.25 - 0.1.
  EXPECT_NEAR(ConvexCircleGap(kSquare, Vec2(0.5, 0.25), 0.1), -0.35, 1e-12);
}

}  // namespace
}  // namespace depbench::sim
