// Plan() of the three standard baselines (dwa, vfh_plus, ftg) on the fixed 360-beam scans
// every planner benchmark uses (bench/bench_inputs.h), so their figures compare with DEP's
// and VPH's (docs/performance.md). Issue 14's budget: median <= 20 us per scan.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "bench/bench_inputs.h"
#include "bench/plan_timing.h"
#include "planners/planner.h"
#include "planners/registry.h"

namespace {

using depbench::planners::Planner;
using depbench::planners::RobotGeometry;
using depbench::planners::Scan;
using depbench::planners::Twist2;

void RunPlan(benchmark::State& state, const char* name, const Scan& scan) {
  std::string error;
  std::unique_ptr<Planner> planner = depbench::planners::CreatePlanner(name, {}, &error);
  if (!planner) {
    state.SkipWithError(error.c_str());
    return;
  }
  // Cruising at the PD planners' speed, so DWA's window is a typical one; one LiDAR
  // revolution (1 / 5.5 s) per plan, as in a run.
  depbench::bench::TimePlans(state, *planner, scan, depbench::bench::kPlanPose,
                             depbench::bench::kPlanGoal, RobotGeometry{}, Twist2{0.2, 0.1},
                             1.0 / 5.5);
}

template <const char* kName>
void Clutter(benchmark::State& s) { RunPlan(s, kName, depbench::bench::ClutterScan()); }
template <const char* kName>
void InsideU(benchmark::State& s) { RunPlan(s, kName, depbench::bench::UScan()); }
template <const char* kName>
void Open(benchmark::State& s) { RunPlan(s, kName, depbench::bench::OpenScan()); }

constexpr char kDwa[] = "dwa";
constexpr char kVfh[] = "vfh_plus";
constexpr char kFtg[] = "ftg";

#define DEPBENCH_BASELINE(fn, name)                                                        \
  BENCHMARK(fn<name>)->Name(#fn "/" #name)->MinWarmUpTime(0.2)->Repetitions(15)->ReportAggregatesOnly(true)

DEPBENCH_BASELINE(Clutter, kDwa);
DEPBENCH_BASELINE(InsideU, kDwa);
DEPBENCH_BASELINE(Open, kDwa);
DEPBENCH_BASELINE(Clutter, kVfh);
DEPBENCH_BASELINE(InsideU, kVfh);
DEPBENCH_BASELINE(Open, kVfh);
DEPBENCH_BASELINE(Clutter, kFtg);
DEPBENCH_BASELINE(InsideU, kFtg);
DEPBENCH_BASELINE(Open, kFtg);

}  // namespace

BENCHMARK_MAIN();
