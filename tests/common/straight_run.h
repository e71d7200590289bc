// A room with one box and a run straight across it at constant speed: the fixed input of the
// picture and report tests, whose expected values follow from it by hand.
#pragma once

#include <string>
#include <utility>

#include "sim/run_record.h"
#include "sim/scenario.h"

namespace depbench::test {

/// A room from (0, 0) to `size` (m) with one 1 x 0.6 m box at `box_center`; start 1 m from
/// the left wall on the middle line heading +x, the goal 1 m from the right wall on it.
inline sim::Scenario BoxRoom(const std::string& name, const planners::Vec2& size,
                             const planners::Vec2& box_center) {
  sim::Scenario s;
  s.name = name;
  s.world.bounds = std::make_pair(planners::Vec2(0.0, 0.0), size);
  sim::Box box;
  box.center = box_center;
  box.size = planners::Vec2(1.0, 0.6);
  s.world.obstacles.push_back(box);
  s.start = {1.0, 0.5 * size.y(), 0.0};
  s.goal = {size.x() - 1.0, 0.5 * size.y(), 0.0};
  return s;
}

/// A successful run of `planner` along the line y from x = 1 at 0.25 m/s: samples i = 0 ..
/// `steps` at t = i * dt (s), odometry equal to the truth, clearance 1 m; it ends at
/// steps * dt s, danger distance 0.1 m.
inline sim::RunRecord StraightRun(const std::string& scenario, const std::string& planner, double y,
                                  double dt, int steps) {
  sim::RunRecord r;
  r.scenario = scenario;
  r.planner = planner;
  r.outcome = sim::Outcome::kSuccess;
  r.sim_time_s = steps * dt;
  r.danger_distance_m = 0.1;
  for (int i = 0; i <= steps; ++i) {
    sim::TrajectorySample s;
    s.t = i * dt;
    s.truth = {1.0 + 0.25 * s.t, y, 0.0};
    s.odom = s.truth;
    s.v = 0.25;
    s.clearance = 1.0;
    r.trajectory.push_back(s);
  }
  return r;
}

}  // namespace depbench::test
