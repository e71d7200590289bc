// The closed loop: simulation <-> controller <-> planner, until the goal, a collision,
// the time limit or "stuck". The one place that wires the three together, shared by the
// CLI, suites, tests and benchmarks (STYLE.md 7). One physics step is a fixed sequence of
// named stages over the run's state: sense -> plan -> control -> step -> monitors -> record.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "planners/config.h"
#include "sim/run_record.h"
#include "sim/scenario.h"

namespace depbench::sim {

/// The configuration `planner_name` runs with: its defaults, then
/// scenario.planner_params[planner_name], then `overrides`, validated once. nullptr with a
/// message ("unknown planner ...", "planners.dep.w_angle: must be ...") otherwise.
std::unique_ptr<planners::PlannerConfig> ResolvePlannerConfig(const Scenario& scenario,
                                                              const std::string& planner_name,
                                                              const planners::ParamMap& overrides,
                                                              std::string* error);

/// Checks that the planner exists and accepts the parameters, without running.
bool CheckPlanner(const Scenario& scenario, const std::string& planner_name,
                  const planners::ParamMap& overrides, std::string* error);

/// Runs `planner_name` on `scenario` with `seed` (parameters as ResolvePlannerConfig). A bad
/// planner name or parameter does not throw: it returns outcome kError with the message
/// (callers that want exit code 2 check with CheckPlanner first).
RunRecord RunEpisode(const Scenario& scenario, const std::string& planner_name,
                     const planners::ParamMap& overrides, std::uint64_t seed,
                     const RunOptions& options = {});

/// The calling thread's CPU time, microseconds (CLOCK_THREAD_CPUTIME_ID): the clock of
/// PlanCycle::cpu_us.
double ThreadCpuMicros();

}  // namespace depbench::sim
