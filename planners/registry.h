// Compiled-in map from planner names to factories (STYLE.md 5).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planners/planner.h"

namespace depbench::planners {

struct PlannerInfo {
  const char* name;     // as given to --planner
  const char* summary;  // one line for `depbench list-planners`
  std::unique_ptr<Planner> (*create)();
};

/// Every planner, in a fixed order.
const std::vector<PlannerInfo>& AllPlanners();

/// A new planner with default parameters, or nullptr with a message naming the known ones.
std::unique_ptr<Planner> CreatePlanner(std::string_view name, std::string* error);

}  // namespace depbench::planners
