// A warm VPH planner does not allocate in Plan() (planner.h: vectors are cleared, not freed).
// Counts calls to the global operator new (tests/common/count_allocations.h).
#include <gtest/gtest.h>

#include "planners/vph/vph.h"
#include "tests/common/count_allocations.h"
#include "tests/vph/vph_test_util.h"

namespace depbench::planners {
namespace {

TEST(VphAllocation, WarmPlanDoesNotAllocate) {
  vph_test::VphRig rig;
  Planner* p = &rig.planner();
  Scan a = vph_test::UniformScan(360);  // open: one full valley
  Scan b = vph_test::UniformScan(360);  // three obstacles: three valleys
  vph_test::SetBeams(&b, 350, 10, 1.2);
  vph_test::SetBeams(&b, 100, 110, 1.5);
  vph_test::SetBeams(&b, 220, 230, 1.8);
  const Pose2 pose;
  const Pose2 goal{20.0, 0.0, 0.0};
  const RobotGeometry robot;
  const Twist2 v;
  const DriveLimits limits;
  p->Plan(PlannerInput{b, pose, goal, robot, 0.0, v, limits});  // warm-up: sizes every vector
  p->Plan(PlannerInput{a, pose, goal, robot, 0.02, v, limits});
  const long before = test::AllocationCount();
  p->Plan(PlannerInput{b, pose, goal, robot, 0.04, v, limits});
  p->Plan(PlannerInput{a, pose, goal, robot, 0.06, v, limits});
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_EQ(rig.diagnostics().valleys.size(), 1u);  // the open scan's one valley
}

}  // namespace
}  // namespace depbench::planners
