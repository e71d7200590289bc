// Every registered planner returns finite output for the scans that break naive code:
// nothing seen at all, boxed in at minimum range, a single beam, and the goal exactly at
// the robot's position (zero-length goal vector, atan2(0, 0)).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "planners/planner.h"
#include "planners/registry.h"

namespace depbench::planners {
namespace {

Scan RegularScan(int n, double range) {
  Scan s;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    s.angles.push_back(a > std::numbers::pi ? a - 2.0 * std::numbers::pi : a);
    s.ranges.push_back(range);
  }
  return s;
}

struct Case {
  const char* name;
  Scan scan;
  Pose2 pose;
  Pose2 goal;
};

std::vector<Case> Cases() {
  const Pose2 origin{0.0, 0.0, 0.0};
  const Pose2 ahead{5.0, 0.0, 0.0};
  const Pose2 odd{12.5, -3.25, 2.9};
  std::vector<Case> c;
  c.push_back({"no_return_goal_ahead", RegularScan(360, kNoReturn), origin, ahead});
  c.push_back({"no_return_goal_here", RegularScan(360, kNoReturn), odd, odd});
  c.push_back({"range_min_goal_ahead", RegularScan(360, 0.15), origin, ahead});
  c.push_back({"range_min_goal_here", RegularScan(360, 0.15), odd, odd});
  c.push_back({"range_max_goal_here", RegularScan(360, 12.0), origin, origin});
  c.push_back({"one_beam_no_return", RegularScan(1, kNoReturn), origin, ahead});
  c.push_back({"one_beam_at_min", RegularScan(1, 0.15), origin, ahead});
  c.push_back({"two_beams_goal_behind", RegularScan(2, 1.0), origin, Pose2{-5.0, 0.0, 0.0}});
  // Goal a hair away: the goal vector's length is 1e-12 m, its direction ill-defined.
  c.push_back({"goal_a_hair_away", RegularScan(360, 0.15), origin, Pose2{1e-12, -1e-12, 0.0}});
  // Far from the origin: 1e6 m, where a float-sized mistake would show.
  c.push_back({"far_away", RegularScan(360, 0.5), Pose2{1e6, -1e6, -3.0}, Pose2{1e6 + 3.0, -1e6, 0.0}});
  return c;
}

TEST(PlannerGuard, EveryPlannerReturnsFiniteOutputOnDegenerateScans) {
  const RobotGeometry robot;
  ASSERT_GE(AllPlanners().size(), 3u);  // direct, dep, vph at least
  for (const PlannerInfo& info : AllPlanners()) {
    for (const Case& c : Cases()) {
      auto planner = info.create();
      // Three cycles in a row: planners carry state (turning hysteresis, last direction).
      for (int cycle = 0; cycle < 3; ++cycle) {
        const PlannerInput in{c.scan, c.pose, c.goal, robot, 0.1 * cycle};
        const PlannerOutput out = planner->Plan(in);
        SCOPED_TRACE(std::string(info.name) + " / " + c.name + " / cycle " +
                     std::to_string(cycle));
        EXPECT_TRUE(std::isfinite(out.target.x()) && std::isfinite(out.target.y()))
            << out.target.transpose();
        EXPECT_FALSE(std::isnan(out.speed_cap_mps));
        EXPECT_GE(out.speed_cap_mps, 0.0);
        EXPECT_TRUE(std::isfinite(planner->diagnostics().chosen_direction));
        for (const Candidate& k : planner->diagnostics().candidates) {
          EXPECT_TRUE(std::isfinite(k.point.x()) && std::isfinite(k.point.y()));
          EXPECT_TRUE(std::isfinite(k.cost));
        }
        for (double h : planner->diagnostics().histogram) EXPECT_FALSE(std::isnan(h));
      }
    }
  }
}

TEST(PlannerGuard, EmptyScanIsNotTreatedAsAWall) {
  // With nothing seen and the goal 5 m straight ahead every planner heads for the goal's
  // side: the target lies ahead of the robot (x > 0), not behind or beside it.
  const RobotGeometry robot;
  const Scan scan = RegularScan(360, kNoReturn);
  const Pose2 pose{0.0, 0.0, 0.0};
  const Pose2 goal{5.0, 0.0, 0.0};
  for (const PlannerInfo& info : AllPlanners()) {
    auto planner = info.create();
    const PlannerOutput out = planner->Plan(PlannerInput{scan, pose, goal, robot, 0.0});
    EXPECT_GT(out.target.x(), 0.0) << info.name;
    EXPECT_NE(out.motion, Motion::kStop) << info.name;
  }
}

}  // namespace
}  // namespace depbench::planners
