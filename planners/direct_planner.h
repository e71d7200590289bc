// `direct`: always the goal. Proves the closed loop; no obstacle avoidance at all.
#pragma once

#include <memory>

#include "planners/planner.h"

namespace depbench::planners {

std::unique_ptr<Planner> CreateDirectPlanner();

}  // namespace depbench::planners
