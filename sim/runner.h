// The closed loop: simulation <-> controller <-> planner, until the goal, a collision,
// the time limit or "stuck". The one place that wires the three together, shared by the
// CLI, suites, tests and benchmarks (STYLE.md 7).
#pragma once

#include <cstdint>
#include <string>

#include "planners/params.h"
#include "sim/run_record.h"
#include "sim/scenario.h"

namespace depbench::sim {

/// Runs `planner_name` on `scenario` with `seed`. Planner parameters are the planner's
/// defaults, then scenario.planner_params[planner_name], then `overrides`. A bad planner
/// name or parameter does not throw: it returns outcome kError with the message (callers
/// that want exit code 2 check with CheckPlanner first).
RunRecord RunEpisode(const Scenario& scenario, const std::string& planner_name,
                     const planners::ParamMap& overrides, std::uint64_t seed,
                     const RunOptions& options = {});

/// Checks that the planner exists and accepts the parameters, without running.
bool CheckPlanner(const Scenario& scenario, const std::string& planner_name,
                  const planners::ParamMap& overrides, std::string* error);

}  // namespace depbench::sim
