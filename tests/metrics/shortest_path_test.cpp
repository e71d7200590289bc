// Distances to obstacles and the shortest path against hand-computed geometry.
#include "report/shortest_path.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace depbench::report {
namespace {

using sim::Box;
using sim::Circle;
using sim::Polygon;
using sim::Scenario;
using sim::Wall;

Scenario World(Vec2 lo, Vec2 hi, Vec2 start, Vec2 goal) {
  Scenario s;
  s.name = "test";
  s.world.bounds = std::pair{lo, hi};
  s.start = Pose2{start.x(), start.y(), 0.0};
  s.goal = Pose2{goal.x(), goal.y(), 0.0};
  return s;  // default robot: 0.8 m wide, body [-0.15, 0.65] x [-0.4, 0.4]
}

TEST(DistanceToObstacles, BoxCircleWallPolygon) {
  Scenario s = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  s.world.obstacles.push_back(Box{Vec2(5, 0), Vec2(2, 2), 0.0});  // [4, 6] x [-1, 1]
  EXPECT_NEAR(DistanceToObstacles(s, Vec2(0, 0)), 4.0, 1e-12);          // to the face x = 4
  EXPECT_NEAR(DistanceToObstacles(s, Vec2(7, 2)), std::sqrt(2.0), 1e-12);  // to corner (6, 1)
  EXPECT_EQ(DistanceToObstacles(s, Vec2(5.5, 0.5)), 0.0);              // inside

  Scenario c = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  c.world.obstacles.push_back(Circle{Vec2(0, 5), 1.0});
  EXPECT_NEAR(DistanceToObstacles(c, Vec2(0, 8)), 2.0, 1e-12);  // 8 - 5 - 1
  EXPECT_NEAR(DistanceToObstacles(c, Vec2(3, 9)), 4.0, 1e-12);  // |(3, 4)| - 1 = 5 - 1

  Scenario w = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  w.world.obstacles.push_back(Wall{{Vec2(0, 0), Vec2(2, 0), Vec2(2, 2)}, 0.2});
  EXPECT_NEAR(DistanceToObstacles(w, Vec2(1, 1)), 0.9, 1e-12);   // 1 m to either leg - 0.1
  EXPECT_NEAR(DistanceToObstacles(w, Vec2(-1, 0)), 1.0, 1e-12);  // flat end at x = 0
  // Flat end corner (0, 0.1) from (-1, 1): |(1, 0.9)| = sqrt(1.81).
  EXPECT_NEAR(DistanceToObstacles(w, Vec2(-1, 1)), std::sqrt(1.81), 1e-12);
  // The 90 degree joint at (2, 0) is mitred: sharp outer corner (2.1, -0.1); from (3, -1):
  // |(0.9, 0.9)| = 1.272792 (a round joint would give sqrt(2) - 0.1 = 1.314214).
  EXPECT_NEAR(DistanceToObstacles(w, Vec2(3, -1)), 0.9 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(DistanceToObstacles(w, Vec2(1, 0.05)), 0.0);  // within the 0.1 m half-thickness
  EXPECT_EQ(DistanceToObstacles(w, Vec2(2.08, -0.08)), 0.0);  // inside the mitre filler
  // A hairpin (0,0) -> (2,0) -> (0,0.5) turns by 166 degrees at (2,0): bevelled, the filler
  // is the triangle (2,0), (2,-0.1), (2,0) + 0.1 * (0.2425, 0.9701) = (2.0243, 0.0970).
  // Its centroid (2.008, -0.001) is covered by the filler alone; (2.099, -0.099) would be
  // inside a mitre's 0.82 m spike but is outside the bevel.
  sim::Scenario hp = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  hp.world.obstacles.push_back(Wall{{Vec2(0, 0), Vec2(2, 0), Vec2(0, 0.5)}, 0.2});
  EXPECT_EQ(DistanceToObstacles(hp, Vec2(2.008, -0.001)), 0.0);
  EXPECT_GT(DistanceToObstacles(hp, Vec2(2.099, -0.099)), 0.05);

  // A closed room outline also gets a mitred corner at its first point: (-0.05, -0.05) lies
  // outside both rectangles meeting at (0, 0) and inside the corner filler up to (-0.1, -0.1);
  // (-0.2, -0.2) is |(0.1, 0.1)| = 0.141421 from that sharp corner.
  Scenario room = World({-10, -10}, {10, 10}, {2, 2}, {3, 3});
  room.world.obstacles.push_back(
      Wall{{Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4), Vec2(0, 0)}, 0.2});
  EXPECT_EQ(DistanceToObstacles(room, Vec2(-0.05, -0.05)), 0.0);
  EXPECT_NEAR(DistanceToObstacles(room, Vec2(-0.2, -0.2)), std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(DistanceToObstacles(room, Vec2(2, 2)), 1.9, 1e-12);  // inner faces at 0.1, 3.9

  Scenario p = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  // Clockwise triangle (either winding is allowed).
  p.world.obstacles.push_back(Polygon{{Vec2(0, 3), Vec2(2, 3), Vec2(1, 4)}});
  EXPECT_NEAR(DistanceToObstacles(p, Vec2(1, 1)), 2.0, 1e-12);  // to the base y = 3
  EXPECT_EQ(DistanceToObstacles(p, Vec2(1, 3.5)), 0.0);

  // Nearest of several; no obstacles at all is +inf.
  s.world.obstacles.push_back(Circle{Vec2(-2, 0), 0.5});
  EXPECT_NEAR(DistanceToObstacles(s, Vec2(0, 0)), 1.5, 1e-12);  // 2 - 0.5 beats the box's 4
  EXPECT_EQ(DistanceToObstacles(World({-1, -1}, {1, 1}, {0, 0}, {0.5, 0}), Vec2(0, 0)),
            std::numeric_limits<double>::infinity());
}

TEST(FootprintClearance, BodyPolygonAtPose) {
  Scenario s = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  s.world.obstacles.push_back(Box{Vec2(2, 0), Vec2(1, 1), 0.0});  // [1.5, 2.5] x [-0.5, 0.5]
  // Heading 0: the front edge x = 0.65 faces the box face x = 1.5: 1.5 - 0.65.
  EXPECT_NEAR(FootprintClearance(s, Pose2{0, 0, 0}), 0.85, 1e-12);
  // Heading pi/2: the body spans x in [-0.4, 0.4]: 1.5 - 0.4.
  EXPECT_NEAR(FootprintClearance(s, Pose2{0, 0, std::numbers::pi / 2}), 1.1, 1e-12);
  // Heading pi: the front points away, the rear edge x = +0.15 faces the box: 1.5 - 0.15.
  EXPECT_NEAR(FootprintClearance(s, Pose2{0, 0, std::numbers::pi}), 1.35, 1e-12);
  // Overlap.
  EXPECT_EQ(FootprintClearance(s, Pose2{1.0, 0, 0}), 0.0);

  Scenario c = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  c.world.obstacles.push_back(Circle{Vec2(0, 2), 0.5});
  EXPECT_NEAR(FootprintClearance(c, Pose2{0, 0, 0}), 1.1, 1e-12);  // 2 - 0.4 - 0.5

  Scenario k = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  k.world.obstacles.push_back(Box{Vec2(2, 2), Vec2(1, 1), 0.0});  // nearest corner (1.5, 1.5)
  // Body corner (0.65, 0.4) to box corner (1.5, 1.5): sqrt(0.85^2 + 1.1^2) = sqrt(1.9325).
  EXPECT_NEAR(FootprintClearance(k, Pose2{0, 0, 0}), std::sqrt(1.9325), 1e-12);

  // A wall segment crossing the body without any vertex inside it: 0.
  Scenario w = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  w.world.obstacles.push_back(Wall{{Vec2(0.2, -3), Vec2(0.2, 3)}, 0.02});
  EXPECT_EQ(FootprintClearance(w, Pose2{0, 0, 0}), 0.0);

  // ObstacleDistance gives the same numbers as the one-shot functions.
  const ObstacleDistance field(k);
  EXPECT_EQ(field.ToFootprint(Pose2{0, 0, 0}), FootprintClearance(k, Pose2{0, 0, 0}));
  EXPECT_EQ(field.ToPoint(Vec2(0, 0)), DistanceToObstacles(k, Vec2(0, 0)));
}

// The hint only orders the search: for any hint the value is, to the bit, the smallest of the
// one-obstacle clearances, and the hint comes back as the nearest obstacle's index.
TEST(FootprintClearance, HintChangesNothingButTheOrder) {
  Scenario s = World({-10, -10}, {10, 10}, {0, 0}, {1, 0});
  s.world.obstacles = {Box{Vec2(3, 0), Vec2(1, 1), 0.3}, Circle{Vec2(0, 2.5), 0.4},
                       Polygon{{Vec2(-3, -1), Vec2(-2, -1.5), Vec2(-2.2, 0.5)}},
                       Circle{Vec2(1.5, -2.2), 0.25}, Box{Vec2(-1, 3.5), Vec2(2, 0.5), -0.7}};
  const ObstacleDistance field(s);
  for (int k = 0; k < 40; ++k) {
    const Pose2 pose{-1.2 + 0.07 * k, 0.5 * std::sin(0.3 * k), 0.2 * k};
    double brute = std::numeric_limits<double>::infinity();
    std::size_t nearest = 0;
    for (std::size_t i = 0; i < s.world.obstacles.size(); ++i) {
      Scenario one = s;
      one.world.obstacles = {s.world.obstacles[i]};
      const double d = FootprintClearance(one, pose);
      if (d < brute) {
        brute = d;
        nearest = i;
      }
    }
    for (const std::size_t start : {std::size_t{0}, std::size_t{2}, std::size_t{4}, std::size_t{99}}) {
      std::size_t hint = start;
      EXPECT_EQ(field.ToFootprint(pose, &hint), brute) << k << " " << start;
      EXPECT_EQ(hint, nearest) << k << " " << start;
    }
    EXPECT_EQ(field.ToFootprint(pose), brute);
  }
}

TEST(ShortestPath, EmptyWorldIsTheStraightLine) {
  const Scenario s = World({-1, -1}, {11, 7}, {0, 0}, {10, 5});
  std::string error;
  const double len = ShortestPathLength(s, &error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_NEAR(len, std::sqrt(125.0), 0.01 * std::sqrt(125.0));  // |(10, 5)| = 11.1803 m
  EXPECT_TRUE(Connected(s, &error));
}

TEST(ShortestPath, AroundOneBoxFollowsTheTangents) {
  // Box [4, 6] x [-1, 1] grown by r = 0.4 (half of the 0.8 m width): a 2 x 2 square with
  // quarter circles of radius 0.4 at the corners. From (0, 0) to (10, 0) over the top:
  //   tangent from (0, 0) to the circle at (4, 1): sqrt(|(4, 1)|^2 - 0.4^2) = sqrt(16.84)
  //     = 4.103657;
  //   arc from the tangent point to the top (heading 0): the tangent's heading is
  //     atan2(1, 4) + asin(0.4 / sqrt(17)) = 0.244979 + 0.097167 = 0.342146 rad, so the arc is
  //     0.4 * 0.342146 = 0.136858;
  //   straight along y = 1.4 from x = 4 to 6: 2;
  //   the same on the other side: total 2 * (4.103657 + 0.136858) + 2 = 10.481031 m.
  const double expected = 2.0 * (std::sqrt(16.84) +
                                 0.4 * (std::atan2(1.0, 4.0) + std::asin(0.4 / std::sqrt(17.0)))) +
                          2.0;
  ASSERT_NEAR(expected, 10.481031, 1e-5);
  Scenario s = World({-2, -4}, {12, 4}, {0, 0}, {10, 0});
  s.world.obstacles.push_back(Box{Vec2(5, 0), Vec2(2, 2), 0.0});
  ShortestPath path;
  std::string error;
  ASSERT_TRUE(ComputeShortestPath(s, ShortestPathConfig{}, &path, &error)) << error;
  EXPECT_NEAR(path.inflation_radius_m, 0.4, 1e-12);
  EXPECT_NEAR(path.length_m, expected, 0.02 * expected);
  // The grid may cut the rounded corner by at most a cell, never go through the box:
  // the straight line (10 m) is not reachable.
  EXPECT_GT(path.length_m, 10.3);
  ASSERT_GE(path.points.size(), 3u);
  EXPECT_EQ(path.points.front(), Vec2(0, 0));
  EXPECT_EQ(path.points.back(), Vec2(10, 0));
  double sum = 0.0;
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    sum += (path.points[i] - path.points[i - 1]).norm();
    // Every vertex keeps (nearly) r from the box: at most a cell diagonal less.
    EXPECT_GE(DistanceToObstacles(s, path.points[i]), 0.4 - 0.05 * std::sqrt(2.0));
  }
  EXPECT_NEAR(sum, path.length_m, 1e-9);
  EXPECT_EQ(path.grid_cols, 280);  // 14 m / 0.05
  EXPECT_EQ(path.grid_rows, 160);  // 8 m / 0.05
}

// A wall across the world at x = 5, 0.1 m thick, with an opening of `gap` metres centred on
// y = 3 (wall ends are flat at their end points, so the opening is exactly `gap`).
Scenario Doorway(double gap) {
  Scenario s = World({0, 0}, {10, 6}, {2, 3}, {8, 3});
  const double lo = 3.0 - 0.5 * gap, hi = 3.0 + 0.5 * gap;
  s.world.obstacles.push_back(Wall{{Vec2(5, -1), Vec2(5, lo)}, 0.1});
  s.world.obstacles.push_back(Wall{{Vec2(5, hi), Vec2(5, 7)}, 0.1});
  return s;
}

TEST(ShortestPath, GapNarrowerThanTheRobotIsDisconnected) {
  std::string error;
  // Opening 0.7 m < 0.8 m width.
  const double narrow = ShortestPathLength(Doorway(0.7), &error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(narrow, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(Connected(Doorway(0.7), &error));
  EXPECT_TRUE(error.empty()) << error;
  // Opening 0.9 m > 0.8 m: straight through the middle, 8 - 2 = 6 m.
  const double wide = ShortestPathLength(Doorway(0.9), &error);
  EXPECT_NEAR(wide, 6.0, 0.01 * 6.0);
  EXPECT_TRUE(Connected(Doorway(0.9), &error));
  // A smaller inflation radius opens the narrow door.
  ShortestPathConfig thin;
  thin.inflation_radius = 0.3;
  ShortestPath path;
  ASSERT_TRUE(ComputeShortestPath(Doorway(0.7), thin, &path, &error)) << error;
  EXPECT_NEAR(path.length_m, 6.0, 0.01 * 6.0);
}

TEST(ShortestPath, StartCloserThanTheRadiusCanLeave) {
  // The robot parked 0.3 m from a wall (less than r = 0.4) still finds its way out.
  Scenario s = World({0, 0}, {10, 6}, {1, 0.4}, {9, 3});
  s.world.obstacles.push_back(Wall{{Vec2(-1, 0), Vec2(11, 0)}, 0.2});  // surface y = 0.1
  std::string error;
  const double len = ShortestPathLength(s, &error);
  EXPECT_TRUE(error.empty()) << error;
  const double straight = (Vec2(9, 3) - Vec2(1, 0.4)).norm();  // sqrt(64 + 6.76) = 8.4119
  EXPECT_GE(len, straight - 1e-9);
  EXPECT_NEAR(len, straight, 0.01 * straight);
}

TEST(ShortestPath, BadInputIsAnErrorNotAPath) {
  std::string error;
  Scenario outside = World({0, 0}, {10, 6}, {-1, 3}, {8, 3});
  EXPECT_TRUE(std::isnan(ShortestPathLength(outside, &error)));
  EXPECT_NE(error.find("start position lies outside the world bounds"), std::string::npos) << error;

  Scenario blocked = World({0, 0}, {10, 6}, {2, 3}, {8, 3});
  blocked.world.obstacles.push_back(Circle{Vec2(8, 3), 0.5});
  error.clear();
  EXPECT_TRUE(std::isnan(ShortestPathLength(blocked, &error)));
  EXPECT_NE(error.find("goal position lies inside an obstacle"), std::string::npos) << error;

  ShortestPathConfig bad;
  bad.cell_size = 0.0;
  ShortestPath path;
  EXPECT_FALSE(ComputeShortestPath(Doorway(0.9), bad, &path, &error));
  EXPECT_NE(error.find("cell_size"), std::string::npos) << error;

  ShortestPathConfig tiny;
  tiny.max_cells = 1000;  // 200 x 120 cells needed
  EXPECT_FALSE(ComputeShortestPath(Doorway(0.9), tiny, &path, &error));
  EXPECT_NE(error.find("max_cells"), std::string::npos) << error;
}

TEST(LengthToFirstEntry, HandValues) {
  const std::vector<Vec2> l = {Vec2(0, 0), Vec2(3, 0), Vec2(3, 4)};  // 7 m
  // Radius 1 round (3, 4): entered on the second leg at (3, 3): 3 + 3 = 6 m.
  EXPECT_NEAR(LengthToFirstEntry(l, Vec2(3, 4), 1.0), 6.0, 1e-12);
  // Radius 0: reached only at the end: 7 m; never reached: the whole 7 m.
  EXPECT_NEAR(LengthToFirstEntry(l, Vec2(3, 4), 0.0), 7.0, 1e-12);
  EXPECT_NEAR(LengthToFirstEntry(l, Vec2(10, 10), 1.0), 7.0, 1e-12);
  // The first point already within (|(3,4)| = 5 <= 5): 0.
  EXPECT_EQ(LengthToFirstEntry(l, Vec2(3, 4), 5.0), 0.0);
  // A segment passing through the circle: (0,0) -> (4,0) past (2,1) with radius sqrt(2)
  // enters at x = 2 - 1 = 1 (and would leave at 3).
  EXPECT_NEAR(LengthToFirstEntry({Vec2(0, 0), Vec2(4, 0)}, Vec2(2, 1), std::sqrt(2.0)), 1.0, 1e-12);
  // Entering on a later leg: (0,0) -> (4,0) stays 3 m or more from (4, 3) (radius 1: no
  // entry), then (4,0) -> (4,3) enters its circle at y = 2: 4 + 2 = 6 m.
  EXPECT_NEAR(LengthToFirstEntry({Vec2(0, 0), Vec2(4, 0), Vec2(4, 3)}, Vec2(4, 3), 1.0), 6.0, 1e-12);
  EXPECT_EQ(LengthToFirstEntry({}, Vec2(0, 0), 1.0), 0.0);
}

TEST(ShortestPathCache, PathFromTheSameMemo) {
  const ShortestPathCache cache;
  ShortestPath path;
  std::string error;
  ASSERT_TRUE(cache.Path(Doorway(0.9), &path, &error)) << error;
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(path.length_m, cache.Length(Doorway(0.9), &error));
  EXPECT_EQ(cache.size(), 1u);
  ASSERT_GE(path.points.size(), 2u);
  EXPECT_EQ(path.points.front(), Doorway(0.9).start.position());
  EXPECT_EQ(path.points.back(), Doorway(0.9).goal.position());
  EXPECT_EQ(cache.config().cell_size, ShortestPathConfig{}.cell_size);
}

TEST(ShortestPathCache, OneComputationPerGeometry) {
  const ShortestPathCache cache;
  std::string error;
  const double a = cache.Length(Doorway(0.9), &error);
  const double b = cache.Length(Doorway(0.9), &error);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, ShortestPathLength(Doorway(0.9), &error));
  // Same name, different geometry: a new entry with its own answer.
  EXPECT_EQ(cache.Length(Doorway(0.7), &error), std::numeric_limits<double>::infinity());
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_NE(GeometryHash(Doorway(0.9)), GeometryHash(Doorway(0.7)));
  // The start pose's heading does not change the path, so not the hash either.
  Scenario turned = Doorway(0.9);
  turned.start.theta = 1.0;
  EXPECT_EQ(GeometryHash(turned), GeometryHash(Doorway(0.9)));
}

}  // namespace
}  // namespace depbench::report
