#include "planners/direct_planner.h"

#include <cmath>

namespace depbench::planners {
namespace {

class DirectPlanner final : public Planner {
 public:
  bool Configure(const ParamMap& params, std::string* error) override {
    return ApplyParams({}, params, error);  // no parameters: any name is unknown
  }
  ParamMap Parameters() const override { return {}; }
  void Reset() override { diagnostics_.Clear(); }
  PlannerOutput Plan(const PlannerInput& input) override {
    diagnostics_.Clear();
    diagnostics_.goal_visible = true;
    diagnostics_.mode = "goal";
    const Vec2 goal = input.goal.position();
    const Vec2 local = ToLocal(input.pose, goal);
    diagnostics_.chosen_direction = std::atan2(local.y(), local.x());
    PlannerOutput out;
    out.target = goal;
    out.target_is_goal = true;
    return out;
  }
  const PlanDiagnostics& diagnostics() const override { return diagnostics_; }

 private:
  PlanDiagnostics diagnostics_;
};

}  // namespace

std::unique_ptr<Planner> CreateDirectPlanner() { return std::make_unique<DirectPlanner>(); }

}  // namespace depbench::planners
