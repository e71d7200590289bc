// DEP's Plan() on fixed 360-beam scans (issue 3 target: median <= 5 us on one core).
// The scans are ray-cast from fixed shapes (bench/bench_inputs.h), so every run sees the same bytes.
#include <benchmark/benchmark.h>

#include <memory>
#include <numbers>
#include <vector>

#include "bench/bench_inputs.h"
#include "bench/plan_timing.h"
#include "planners/dep/dep.h"
#include "planners/dep/dep_steps.h"
#include "planners/planner.h"
#include "suites/perf.h"

namespace {

using depbench::planners::MakeDepPlanner;
using depbench::planners::Twist2;
using depbench::planners::Planner;
using depbench::planners::RobotGeometry;
using depbench::planners::Scan;

using depbench::bench::ClutterScan;
using depbench::bench::UScan;

const Twist2 kStill;

void RunPlan(benchmark::State& state, const Scan& scan) {
  std::unique_ptr<Planner> planner = MakeDepPlanner();
  std::vector<int> collision;
  std::vector<depbench::planners::dep::Obstacle> obstacles;
  depbench::planners::dep::DetectCollisions(scan, 2.0, &collision);
  depbench::planners::dep::ClusterObstacles(collision, 360, 3, &obstacles);
  depbench::bench::TimePlans(state, *planner, scan, depbench::bench::kPlanPose,
                             depbench::bench::kPlanGoal, RobotGeometry{}, kStill, 0.0);
  state.counters["collision_beams"] = static_cast<double>(collision.size());
  state.counters["obstacles"] = static_cast<double>(obstacles.size());
  state.counters["valid_segments"] =
      static_cast<double>(planner->diagnostics().FindPoints("evasion_left")->points.size());
  state.counters["candidates"] =
      static_cast<double>(planner->diagnostics().FindPoints("candidates")->points.size());
}

void BM_DepPlanClutter(benchmark::State& state) { RunPlan(state, ClutterScan()); }

// The scan `depbench bench` times (planner_median_us): paper_4_2_corridor's first scan from
// its start, walls 1 m to each side, so most returns lie within the body's swept disc.
void BM_DepPlanCorridorStart(benchmark::State& state) {
  const depbench::sim::Scenario& c = depbench::bench::Corridor();
  const Scan scan = depbench::suites::FirstScan(c, c.seed);
  std::unique_ptr<Planner> planner = MakeDepPlanner();
  depbench::bench::TimePlans(state, *planner, scan, c.start, c.goal, c.robot.geometry, kStill,
                             0.0);
  state.counters["candidates"] =
      static_cast<double>(planner->diagnostics().FindPoints("candidates")->points.size());
}
void BM_DepPlanInsideU(benchmark::State& state) { RunPlan(state, UScan()); }

BENCHMARK(BM_DepPlanClutter)->MinWarmUpTime(0.2)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_DepPlanInsideU)->MinWarmUpTime(0.2)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_DepPlanCorridorStart)
    ->MinWarmUpTime(0.2)
    ->Repetitions(15)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
