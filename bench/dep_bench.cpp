// DEP's Plan() on fixed 360-beam scans (issue 3 target: median <= 5 us on one core).
// The scans are ray-cast here from fixed shapes, so every run sees the same bytes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "planners/dep/dep.h"
#include "planners/dep/dep_steps.h"
#include "planners/planner.h"

namespace {

using depbench::planners::CreateDepPlanner;
using depbench::planners::Planner;
using depbench::planners::PlannerInput;
using depbench::planners::Pose2;
using depbench::planners::RobotGeometry;
using depbench::planners::Scan;
using depbench::planners::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Circle {
  Vec2 c;
  double r;
};
struct Wall {
  Vec2 a, b;
};

// Distance along the unit ray u from the origin to the first hit, or +inf.
double Hit(const Vec2& u, const Circle& k) {
  const double b = u.dot(k.c);
  const double disc = b * b - (k.c.squaredNorm() - k.r * k.r);
  if (disc < 0.0) return kInf;
  const double t = b - std::sqrt(disc);
  return t > 0.0 ? t : kInf;
}
double Hit(const Vec2& u, const Wall& w) {
  const Vec2 e = w.b - w.a;
  const double den = u.x() * e.y() - u.y() * e.x();
  if (std::abs(den) < 1e-12) return kInf;
  const double t = (w.a.x() * e.y() - w.a.y() * e.x()) / den;
  const double s = (w.a.x() * u.y() - w.a.y() * u.x()) / den;
  return (t > 0.0 && s >= 0.0 && s <= 1.0) ? t : kInf;
}

Scan CastScan(const std::vector<Circle>& circles, const std::vector<Wall>& walls) {
  Scan s;
  const int n = 360;
  s.ranges.resize(n);
  s.angles.resize(n);
  for (int i = 0; i < n; ++i) {
    const double a = depbench::planners::dep::BeamAngle(i, n);
    const Vec2 u(std::cos(a), std::sin(a));
    double t = 6.0;  // the room's walls, beyond d_max: returns that are not collisions
    for (const Circle& k : circles) t = std::min(t, Hit(u, k));
    for (const Wall& w : walls) t = std::min(t, Hit(u, w));
    s.angles[static_cast<std::size_t>(i)] = a;
    s.ranges[static_cast<std::size_t>(i)] = t;
  }
  return s;
}

// Five obstacles within d_max of the LiDAR (LiDAR frame): a wall ahead and four posts,
// some gaps passable, some not.
Scan ClutterScan() {
  return CastScan({{Vec2(0.2, 1.6), 0.2},
                   {Vec2(-1.5, 0.6), 0.3},
                   {Vec2(-0.9, -1.4), 0.25},
                   {Vec2(1.0, -1.4), 0.2}},
                  {{Vec2(1.6, -0.5), Vec2(1.7, 0.5)}});
}

// Inside a U 1.8 m wide: about 300 of 360 beams collide (the costliest visibility check).
Scan UScan() {
  return CastScan({}, {{Vec2(1.0, -0.9), Vec2(1.0, 0.9)},
                       {Vec2(-3.0, 0.9), Vec2(1.0, 0.9)},
                       {Vec2(-3.0, -0.9), Vec2(1.0, -0.9)}});
}

void RunPlan(benchmark::State& state, const Scan& scan) {
  std::unique_ptr<Planner> planner = CreateDepPlanner();
  const Pose2 pose{1.0, 2.0, 0.4};
  const Pose2 goal{8.0, 3.0, 0.0};
  const RobotGeometry robot;
  std::vector<int> collision;
  std::vector<depbench::planners::dep::Obstacle> obstacles;
  depbench::planners::dep::DetectCollisions(scan, 2.0, &collision);
  depbench::planners::dep::ClusterObstacles(collision, 360, 3, &obstacles);
  for (auto _ : state) {
    const PlannerInput in{scan, pose, goal, robot, 0.0};
    benchmark::DoNotOptimize(planner->Plan(in));
    benchmark::ClobberMemory();
  }
  state.counters["collision_beams"] = static_cast<double>(collision.size());
  state.counters["obstacles"] = static_cast<double>(obstacles.size());
  state.counters["valid_segments"] =
      static_cast<double>(planner->diagnostics().evasion_left.size());
  state.counters["candidates"] = static_cast<double>(planner->diagnostics().candidates.size());
}

void BM_DepPlanClutter(benchmark::State& state) { RunPlan(state, ClutterScan()); }
void BM_DepPlanInsideU(benchmark::State& state) { RunPlan(state, UScan()); }

BENCHMARK(BM_DepPlanClutter)->MinWarmUpTime(0.2)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_DepPlanInsideU)->MinWarmUpTime(0.2)->Repetitions(15)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
