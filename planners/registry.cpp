#include "planners/registry.h"

#include "planners/dep/dep.h"
#include "planners/direct_planner.h"
#include "planners/vph/vph.h"

namespace depbench::planners {

const std::vector<PlannerInfo>& AllPlanners() {
  // One line per planner; keep the order stable (it is the order of `list-planners`).
  static const std::vector<PlannerInfo> kPlanners = {
      {"direct", "Always the goal, no avoidance: proves the closed loop.", &CreateDirectPlanner},
      {"dep", "The paper's Dynamic Evasion Points planner (Sec. 3).", &CreateDepPlanner},
      {"vph", "Vector Polar Histogram (An & Wang 2004) with the valley clipping of Sec. 4.2.",
       &CreateVphPlanner},
      {"vph_noclip", "The same VPH without valley clipping (the original method).",
       &CreateVphNoClipPlanner},
  };
  return kPlanners;
}

std::unique_ptr<Planner> CreatePlanner(std::string_view name, std::string* error) {
  std::string known;
  for (const PlannerInfo& info : AllPlanners()) {
    if (name == info.name) return info.create();
    known += known.empty() ? "" : ", ";
    known += info.name;
  }
  if (error) *error = "unknown planner '" + std::string(name) + "' (known: " + known + ")";
  return nullptr;
}

}  // namespace depbench::planners
