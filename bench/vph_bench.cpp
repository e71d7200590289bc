// VPH's Plan() on fixed 360-beam scans (issue 4: median <= 20 us on one core). The scans
// are ray-cast here from fixed shapes, the same shapes as bench/dep_bench.cpp, so the two
// planners are timed on the same inputs.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "planners/planner.h"
#include "planners/vph/vph.h"

namespace {

using depbench::planners::Planner;
using depbench::planners::PlannerInput;
using depbench::planners::Pose2;
using depbench::planners::RobotGeometry;
using depbench::planners::Scan;
using depbench::planners::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBeams = 360;

struct Post {
  Vec2 centre;
  double radius;
};
struct Segment {
  Vec2 a, b;
};

// First hit of the unit ray u from the LiDAR (origin) with a post, metres, or +inf.
double RayHit(const Vec2& u, const Post& p) {
  const double along = u.dot(p.centre);
  const double disc = along * along - (p.centre.squaredNorm() - p.radius * p.radius);
  if (disc < 0.0) return kInf;
  const double t = along - std::sqrt(disc);
  return t > 0.0 ? t : kInf;
}
// ... with a wall segment.
double RayHit(const Vec2& u, const Segment& w) {
  const Vec2 e = w.b - w.a;
  const double den = u.x() * e.y() - u.y() * e.x();
  if (std::abs(den) < 1e-12) return kInf;
  const double t = (w.a.x() * e.y() - w.a.y() * e.x()) / den;
  const double s = (w.a.x() * u.y() - w.a.y() * u.x()) / den;
  return (t > 0.0 && s >= 0.0 && s <= 1.0) ? t : kInf;
}

Scan Cast(const std::vector<Post>& posts, const std::vector<Segment>& walls, double room_m) {
  Scan s;
  s.ranges.resize(kBeams);
  s.angles.resize(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    double a = 2.0 * std::numbers::pi * i / kBeams;
    if (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
    const Vec2 u(std::cos(a), std::sin(a));
    double t = room_m;  // a room around everything
    for (const Post& p : posts) t = std::min(t, RayHit(u, p));
    for (const Segment& w : walls) t = std::min(t, RayHit(u, w));
    s.angles[static_cast<std::size_t>(i)] = a;
    s.ranges[static_cast<std::size_t>(i)] = t;
  }
  return s;
}

// Five obstacles within 2 m of the LiDAR: a wall ahead and four posts (as dep_bench.cpp).
Scan ClutterScan() {
  return Cast({{Vec2(0.2, 1.6), 0.2},
               {Vec2(-1.5, 0.6), 0.3},
               {Vec2(-0.9, -1.4), 0.25},
               {Vec2(1.0, -1.4), 0.2}},
              {{Vec2(1.6, -0.5), Vec2(1.7, 0.5)}}, 6.0);
}

// Inside a U 1.8 m wide: about 300 beams within 3 m, the widest enlargement windows.
Scan UScan() {
  return Cast({}, {{Vec2(1.0, -0.9), Vec2(1.0, 0.9)},
                   {Vec2(-3.0, 0.9), Vec2(1.0, 0.9)},
                   {Vec2(-3.0, -0.9), Vec2(1.0, -0.9)}},
              6.0);
}

// Open field, nothing within 12 m: every beam a no-return (the cheapest case).
Scan OpenScan() {
  Scan s = Cast({}, {}, 12.0);
  std::fill(s.ranges.begin(), s.ranges.end(), depbench::planners::kNoReturn);
  return s;
}

void RunPlan(benchmark::State& state, const Scan& scan, bool clip) {
  std::unique_ptr<Planner> planner = clip ? depbench::planners::CreateVphPlanner()
                                          : depbench::planners::CreateVphNoClipPlanner();
  const Pose2 pose{1.0, 2.0, 0.4};
  // Beyond every obstacle: valley mode in the clutter and the U, goal mode in the open.
  const Pose2 goal{8.0, 3.0, 0.0};
  const RobotGeometry robot;
  for (auto _ : state) {
    const PlannerInput in{scan, pose, goal, robot, 0.0};
    benchmark::DoNotOptimize(planner->Plan(in));
    benchmark::ClobberMemory();
  }
  const auto& d = planner->diagnostics();
  state.counters["valleys"] = static_cast<double>(d.valleys.size());
  state.counters["chosen_deg"] = d.chosen_direction * 180.0 / std::numbers::pi;
}

void BM_VphPlanClutter(benchmark::State& state) { RunPlan(state, ClutterScan(), true); }
void BM_VphNoClipPlanClutter(benchmark::State& state) { RunPlan(state, ClutterScan(), false); }
void BM_VphPlanInsideU(benchmark::State& state) { RunPlan(state, UScan(), true); }
void BM_VphPlanOpen(benchmark::State& state) { RunPlan(state, OpenScan(), true); }

BENCHMARK(BM_VphPlanClutter)->MinWarmUpTime(0.2)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_VphNoClipPlanClutter)
    ->MinWarmUpTime(0.2)
    ->Repetitions(15)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_VphPlanInsideU)->MinWarmUpTime(0.2)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_VphPlanOpen)->MinWarmUpTime(0.2)->Repetitions(15)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
