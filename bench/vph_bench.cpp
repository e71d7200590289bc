// VPH's Plan() on fixed 360-beam scans (issue 4: median <= 20 us on one core). The scans
// are ray-cast from fixed shapes, the same as bench/dep_bench.cpp's (bench/bench_inputs.h),
// so the two planners are timed on the same inputs.
#include <benchmark/benchmark.h>

#include <memory>
#include <numbers>
#include <vector>

#include "bench/bench_inputs.h"
#include "bench/plan_timing.h"
#include "planners/planner.h"
#include "planners/vph/vph.h"

namespace {

using depbench::planners::Planner;
using depbench::planners::RobotGeometry;
using depbench::planners::Scan;

constexpr double kInf = std::numeric_limits<double>::infinity();
using depbench::bench::ClutterScan;
using depbench::bench::OpenScan;
using depbench::bench::UScan;

void RunPlan(benchmark::State& state, const Scan& scan, bool clip) {
  depbench::planners::VphConfig config;
  config.clip = clip;
  std::unique_ptr<Planner> planner = depbench::planners::MakeVphPlanner(config);
  // Beyond every obstacle: valley mode in the clutter and the U, goal mode in the open.
  depbench::bench::TimePlans(state, *planner, scan, depbench::bench::kPlanPose,
                             depbench::bench::kPlanGoal, RobotGeometry{},
                             depbench::planners::Twist2{}, 0.0);
  const auto& d = planner->diagnostics();
  double valley_beams = 0.0;
  for (double f : d.FindPolar("valleys")->values) valley_beams += f;
  state.counters["valley_beams"] = valley_beams;
  state.counters["chosen_deg"] = d.Scalar("bearing") * 180.0 / std::numbers::pi;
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
