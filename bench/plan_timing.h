// The timed loop of the planner benchmarks: one Plan() per iteration on a fixed input, its
// result kept from the optimiser, so every planner is timed the same way.
#pragma once

#include <benchmark/benchmark.h>

#include "planners/planner.h"

namespace depbench::bench {

/// Where the planner benchmarks put the robot, (1, 2) heading 0.4 rad, and the goal, (8, 3):
/// beyond every obstacle of the fixed scans (bench_inputs.h).
inline constexpr planners::Pose2 kPlanPose{1.0, 2.0, 0.4};
inline constexpr planners::Pose2 kPlanGoal{8.0, 3.0, 0.0};

/// Times `planner`.Plan() on `scan` from `pose` to `goal`, at `velocity` with the default
/// drive limits; the clock advances by `period_s` before each plan (0: every plan at t = 0).
inline void TimePlans(benchmark::State& state, planners::Planner& planner,
                      const planners::Scan& scan, const planners::Pose2& pose,
                      const planners::Pose2& goal, const planners::RobotGeometry& robot,
                      const planners::Twist2& velocity, double period_s) {
  const planners::DriveLimits limits;
  double t = 0.0;
  for (auto _ : state) {
    t += period_s;
    const planners::PlannerInput in{scan, pose, goal, robot, t, velocity, limits};
    benchmark::DoNotOptimize(planner.Plan(in));
    benchmark::ClobberMemory();
  }
}

}  // namespace depbench::bench
