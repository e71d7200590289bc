// One whole closed-loop run of paper_4_2_corridor with the default settings (200 Hz physics,
// 360 beams at 5.5 Hz rotating, 50 Hz trajectory logging, diagnostics kept), planner dep and
// vph. Counter sim_s_per_wall_s is the real-time factor (issue 7 target: >= 1000 on one core).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "bench/bench_inputs.h"
#include "sim/runner.h"
#include "sim/scenario_io.h"

namespace {

using depbench::sim::Scenario;

using depbench::bench::Corridor;

void RunCorridor(benchmark::State& state, const char* planner) {
  const Scenario& s = Corridor();
  double sim_s = 0.0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const depbench::sim::RunRecord r = depbench::sim::RunEpisode(s, planner, {}, s.seed);
    sim_s += r.sim_time_s;
    steps += r.steps;
    benchmark::DoNotOptimize(r.trajectory_hash);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["steps_per_run"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
}

void BM_ClosedLoopCorridorDep(benchmark::State& state) { RunCorridor(state, "dep"); }
void BM_ClosedLoopCorridorVph(benchmark::State& state) { RunCorridor(state, "vph"); }

BENCHMARK(BM_ClosedLoopCorridorDep)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.5)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ClosedLoopCorridorVph)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.5)
    ->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
