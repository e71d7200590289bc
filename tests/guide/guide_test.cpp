// The global guide (docs/guide.md): hand-computed grid cases, the scan marking and clearing,
// and the carrot's bits.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <string>

#include "planners/guide/guide.h"

namespace depbench::planners::guide {
namespace {

GuideConfig Grid() {
  GuideConfig c;
  c.mode = GuideMode::kGrid;
  c.window_margin = 3.0;  // with start (0, 0): cells from -3 m, centres at -2.95, -2.85, ...
  c.lookahead = 1.5;      // the carrots below are worked out for 1.5 m
  return c;
}

// A wall of marked cell centres along y = 2.05 across the whole window (x from -2.95 to
// 2.95), except the open interval (gap_lo, gap_hi) of cell centres.
void Wall(Guide& g, double gap_lo, double gap_hi) {
  for (int k = 0; k < 60; ++k) {
    const double x = -2.95 + 0.1 * k;
    if (x > gap_lo + 1e-9 && x < gap_hi - 1e-9) continue;
    g.MarkPoint(Vec2(x, 2.05));
  }
}

// Our robot: 0.8 m wide, so the inflation radius is 0.4 + 0.05 = 0.45 m.
constexpr double kInflation = 0.45;

// The path's point on the wall's row of cells.
Vec2 CrossingOfRow(const std::vector<Vec2>& path, double y) {
  for (const Vec2& p : path) {
    if (std::fabs(p.y() - y) < 1e-9) return p;
  }
  return Vec2(NAN, NAN);
}

TEST(Guide, PathGoesThroughTheGapInAWall) {
  Guide g(Grid());
  ASSERT_TRUE(g.Begin(Vec2(0, 0), Vec2(0, 4)));
  // Marked up to x = 0.45 and from x = 1.75 (1.3 m between centres): a cell centre on the
  // wall's row is 0.45 m or more from both only for x in [0.9, 1.3], the centres 0.95 to 1.25.
  Wall(g, 0.45, 1.75);
  EXPECT_TRUE(g.Occupied(Vec2(0.45, 2.05)));
  EXPECT_FALSE(g.Occupied(Vec2(1.05, 2.05)));
  ASSERT_TRUE(g.Replan(Vec2(0, 0), Vec2(0, 4), kInflation));
  const Vec2 c = CrossingOfRow(g.path(), 2.05);
  EXPECT_GE(c.x(), 0.95 - 1e-9);
  EXPECT_LE(c.x(), 1.25 + 1e-9);
  EXPECT_EQ(g.path().front(), Vec2(0, 0));
  EXPECT_EQ(g.path().back(), Vec2(0, 4));
}

TEST(Guide, InflationClosesAGapNarrowerThanTheBody) {
  // 0.7 m between marked centres: every centre between is under 0.45 m from one of them.
  Guide g(Grid());
  ASSERT_TRUE(g.Begin(Vec2(0, 0), Vec2(0, 4)));
  Wall(g, 0.45, 1.15);
  EXPECT_FALSE(g.Replan(Vec2(0, 0), Vec2(0, 4), kInflation));
  EXPECT_TRUE(g.path().empty());
  EXPECT_EQ(g.counts().no_path, 1);
  // 1.0 m between centres leaves x = 0.95 alone, 0.5 m from both: the body passes.
  Guide h(Grid());
  ASSERT_TRUE(h.Begin(Vec2(0, 0), Vec2(0, 4)));
  Wall(h, 0.45, 1.45);
  ASSERT_TRUE(h.Replan(Vec2(0, 0), Vec2(0, 4), kInflation));
  EXPECT_NEAR(CrossingOfRow(h.path(), 2.05).x(), 0.95, 1e-9);
}

TEST(Guide, NoPathGivesTheRealGoal) {
  Guide g(Grid());
  ASSERT_TRUE(g.Begin(Vec2(0, 0), Vec2(0, 4)));
  Wall(g, 10.0, 10.0);  // no gap
  EXPECT_FALSE(g.Replan(Vec2(0, 0), Vec2(0, 4), kInflation));
  const Pose2 goal{0.0, 4.0, 1.25};
  const Pose2 c = g.Carrot(Vec2(0, 0), goal);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(c.x), std::bit_cast<std::uint64_t>(goal.x));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(c.y), std::bit_cast<std::uint64_t>(goal.y));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(c.theta), std::bit_cast<std::uint64_t>(goal.theta));
}

TEST(Guide, CarrotLeadsOutOfAPocketNotIntoIt) {
  // A U open downwards, the robot inside at the origin, the goal 6 m up beyond its closed
  // end: top wall y = 1.45 for x in [-1.45, 1.45], sides x = +-1.45 from y = -0.95 up.
  Guide g(Grid());
  const Vec2 goal(0, 6);
  ASSERT_TRUE(g.Begin(Vec2(0, 0), goal));
  for (int k = 0; k <= 29; ++k) {
    const double t = -1.45 + 0.1 * k;
    g.MarkPoint(Vec2(t, 1.45));
    if (t + 0.5 <= 1.45 + 1e-9) {
      g.MarkPoint(Vec2(-1.45, t + 0.5));
      g.MarkPoint(Vec2(1.45, t + 0.5));
    }
  }
  ASSERT_TRUE(g.Replan(Vec2(0, 0), goal, kInflation));
  // Out through the open end: below the sides' last cell (y = -0.95) by an inflation radius.
  double lowest = 0.0;
  for (const Vec2& p : g.path()) lowest = std::min(lowest, p.y());
  EXPECT_LE(lowest, -0.95 - kInflation);
  // The straight line is 6 m; out and round is at least 2 x 1.4 m down and up again more.
  const Pose2 c = g.Carrot(Vec2(0, 0), Pose2{goal.x(), goal.y(), 0.0});
  EXPECT_LT(c.y, -0.5) << "the carrot must lead down out of the pocket";
  // 1.5 m of path from the origin: the carrot is at most 1.5 m away, at least 1 m.
  EXPECT_LE(c.x * c.x + c.y * c.y, 1.5 * 1.5 + 1e-9);
  EXPECT_GE(c.x * c.x + c.y * c.y, 1.0);
}

TEST(Guide, CarrotIsOnThePathOrTheGoalWithinLookahead) {
  Guide g(Grid());
  ASSERT_TRUE(g.Begin(Vec2(0, 0), Vec2(0, 4)));
  ASSERT_TRUE(g.Replan(Vec2(0, 0), Vec2(0, 4), kInflation));
  // Open field: the path runs up the cell centres next to x = 0 (x = +-0.05).
  const Pose2 c = g.Carrot(Vec2(0, 0), Pose2{0, 4, 0});
  EXPECT_NEAR(c.y, 1.5, 0.1);
  EXPECT_LE(std::fabs(c.x), 0.05 + 1e-9);
  EXPECT_NEAR(c.theta, M_PI / 2, 0.8);  // along the path, up to a diagonal step
  // 1 m from the goal along the path: the goal itself.
  const Pose2 near = g.Carrot(Vec2(0.05, 3.0), Pose2{0, 4, 0.5});
  EXPECT_EQ(near.x, 0.0);
  EXPECT_EQ(near.y, 4.0);
  EXPECT_EQ(near.theta, 0.5);
}

// A 4-beam full-circle scan (beam i at i pi / 2), ranges as given.
Scan FourBeams(double ahead, double left, double behind, double right) {
  Scan s;
  s.ranges = {ahead, left, behind, right};
  s.range_max = 12.0;
  return s;
}

TEST(Guide, StepMarksReturnsAndBeamsClearThem) {
  const RobotGeometry robot;  // LiDAR 0.35 m ahead of the axle
  const Pose2 pose{0, 0, 0};
  const Pose2 goal{5, 0, 0};  // the window reaches x = 8 m
  const Twist2 v;
  const DriveLimits limits;
  Guide g(Grid());
  const Scan hit = FourBeams(2.0, kNoReturn, kNoReturn, kNoReturn);
  g.Step(PlannerInput{hit, pose, goal, robot, 0.0, v, limits});
  EXPECT_TRUE(g.Occupied(Vec2(2.35, 0.0)));  // 0.35 + 2.0 m ahead
  // One hit scores 2, one pass takes 1: a beam that now reaches 4 m clears it.
  const Scan through = FourBeams(4.0, kNoReturn, kNoReturn, kNoReturn);
  g.Step(PlannerInput{through, pose, goal, robot, 0.2, v, limits});
  EXPECT_FALSE(g.Occupied(Vec2(2.35, 0.0)));
  EXPECT_TRUE(g.Occupied(Vec2(4.35, 0.0)));
  // Without clearing the mark stays.
  GuideConfig keep = Grid();
  keep.clear_beams = false;
  Guide k(keep);
  k.Step(PlannerInput{hit, pose, goal, robot, 0.0, v, limits});
  k.Step(PlannerInput{through, pose, goal, robot, 0.2, v, limits});
  EXPECT_TRUE(k.Occupied(Vec2(2.35, 0.0)));
}

TEST(Guide, ModeNoneReturnsTheGoalAndDoesNothing) {
  const RobotGeometry robot;
  const Pose2 pose{0, 0, 0};
  const Pose2 goal{0.1, 4, 0.3};
  const Twist2 v;
  const DriveLimits limits;
  Guide g(GuideConfig{});
  const Scan s = FourBeams(2.0, 1.0, 1.0, 1.0);
  const Pose2 out = g.Step(PlannerInput{s, pose, goal, robot, 0.0, v, limits});
  EXPECT_EQ(std::bit_cast<std::uint64_t>(out.x), std::bit_cast<std::uint64_t>(goal.x));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(out.y), std::bit_cast<std::uint64_t>(goal.y));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(out.theta), std::bit_cast<std::uint64_t>(goal.theta));
  EXPECT_EQ(g.counts().replans, 0);
  EXPECT_FALSE(g.Occupied(Vec2(2.35, 0.0)));
}

TEST(Guide, SameInputsGiveTheSameCarrotBits) {
  const RobotGeometry robot;
  const Twist2 v;
  const DriveLimits limits;
  const Pose2 goal{0.3, 6.0, 0.0};
  Guide a(Grid()), b(Grid());
  Scan s;
  s.range_max = 12.0;
  // Returns 1 to 1.5 m all round but for 60 deg ahead, so a path leaves through the opening.
  for (int i = 0; i < 360; ++i) {
    s.ranges.push_back(i <= 30 || i >= 330 ? kNoReturn : 1.0 + 0.5 * std::fabs(std::sin(0.05 * i)));
  }
  for (int k = 0; k < 12; ++k) {
    const Pose2 pose{0.01 * k, 0.02 * k, 0.03 * k};
    const Pose2 ca = a.Step(PlannerInput{s, pose, goal, robot, 0.2 * k, v, limits});
    const Pose2 cb = b.Step(PlannerInput{s, pose, goal, robot, 0.2 * k, v, limits});
    EXPECT_EQ(std::bit_cast<std::uint64_t>(ca.x), std::bit_cast<std::uint64_t>(cb.x)) << k;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(ca.y), std::bit_cast<std::uint64_t>(cb.y)) << k;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(ca.theta), std::bit_cast<std::uint64_t>(cb.theta)) << k;
  }
  // Replans at 0 and every 1 s after (0, 1.0, 2.0 s: k = 0, 5, 10).
  EXPECT_EQ(a.counts().replans, 3);
  EXPECT_EQ(a.path(), b.path());
  // After Reset the same inputs give the same answers again.
  a.Reset();
  Guide c(Grid());
  const Pose2 pose{0, 0, 0};
  const Pose2 ra = a.Step(PlannerInput{s, pose, goal, robot, 0.0, v, limits});
  const Pose2 rc = c.Step(PlannerInput{s, pose, goal, robot, 0.0, v, limits});
  EXPECT_EQ(std::bit_cast<std::uint64_t>(ra.x), std::bit_cast<std::uint64_t>(rc.x));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(ra.y), std::bit_cast<std::uint64_t>(rc.y));
}

TEST(Guide, WindowTooLargeLeavesTheGoal) {
  GuideConfig c = Grid();
  Guide g(c);
  // 1 km apart both ways at 0.1 m: 10 060 x 10 060 cells, over kMaxCells.
  EXPECT_FALSE(g.Begin(Vec2(0, 0), Vec2(1000, 1000)));
  EXPECT_FALSE(g.Replan(Vec2(0, 0), Vec2(1000, 1000), kInflation));
  const Pose2 goal{1000, 1000, 0};
  EXPECT_EQ(g.Carrot(Vec2(0, 0), goal).x, 1000.0);
}

TEST(GuideConfig, ValidateNamesTheKey) {
  std::string error;
  EXPECT_TRUE(GuideConfig{}.Validate(&error)) << error;
  GuideConfig c;
  c.cell_size = 0.0;
  EXPECT_FALSE(c.Validate(&error));
  EXPECT_EQ(error, "guide.cell_size: must be in [0.02, 1] m");
  c = GuideConfig{};
  c.lookahead = NAN;
  EXPECT_FALSE(c.Validate(&error));
  EXPECT_EQ(error, "guide.lookahead: must be in [0.1, 20] m");
  GuideMode m{};
  EXPECT_TRUE(ParseGuideMode("grid", &m));
  EXPECT_EQ(m, GuideMode::kGrid);
  EXPECT_FALSE(ParseGuideMode("Grid", &m));
  EXPECT_STREQ(ToString(GuideMode::kNone), "none");
}

}  // namespace
}  // namespace depbench::planners::guide
