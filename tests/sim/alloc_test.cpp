// The step loop allocates nothing once warm (issue 7): counted through global operator new,
// which this test program replaces (tests/common/count_allocations.h).
#include <cmath>

#include <gtest/gtest.h>

#include "sim/simulation.h"
#include "tests/common/count_allocations.h"
#include "tests/sim/sim_test_util.h"

namespace depbench::sim {
namespace {

TEST(StepLoop, AllocatesNothingOnceWarm) {
  Scenario s;
  s.world.obstacles.push_back(testing::SquareRoom(Vec2(0.0, 0.0), 4.0));
  s.world.obstacles.push_back(Circle{Vec2(2.0, 0.5), 0.4});
  s.lidar.dropout = 0.05;
  s.odometry.tick_noise = 0.05;
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({3.0, 2.5});
  testing::RunSteps(sim, 200);  // warm: first scans published, first contacts made
  const long before = test::AllocationCount();
  double sink = 0.0;
  for (int k = 0; k < 4000; ++k) {  // 20 s: drives into the wall and along it
    sim.Step();
    sink += sim.Clearance(2.0);
    if (sim.scan_ready()) sink += sim.TakeScan().ranges[0];
  }
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_GT(sim.contacts().count, 0);  // the loop did exercise contacts
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(StepLoop, AllocatesNothingOnceWarmWithMovers) {
  Scenario s;
  s.world.obstacles.push_back(testing::SquareRoom(Vec2(0.0, 0.0), 4.0));
  MovingObstacle walker;
  walker.motion = MoverMotion::kSocialForce;
  walker.path = {Vec2(3.0, 0.2), Vec2(-3.0, 0.2), Vec2(0.0, 3.0)};
  walker.speeds = {1.2};
  walker.mode = PathMode::kLoop;
  MovingObstacle cart;
  cart.shape.kind = MoverShape::Kind::kBox;
  cart.shape.size = Vec2(0.6, 1.0);
  cart.motion = MoverMotion::kVelocity;
  cart.start = Vec2(2.0, -2.0);
  cart.velocity = Vec2(0.5, 0.7);
  MovingObstacle shuttle;
  shuttle.shape.kind = MoverShape::Kind::kPolygon;
  shuttle.shape.points = {Vec2(-0.3, -0.2), Vec2(0.4, -0.1), Vec2(0.0, 0.5)};
  shuttle.motion = MoverMotion::kWaypoints;
  shuttle.path = {Vec2(-3.0, -3.0), Vec2(3.0, -3.0), Vec2(3.0, 3.0)};
  shuttle.speeds = {0.8};
  s.world.movers = {walker, cart, shuttle};
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({3.0, 2.5});
  testing::RunSteps(sim, 400);
  const long before = test::AllocationCount();
  double sink = 0.0;
  for (int k = 0; k < 4000; ++k) {
    sim.Step();
    sink += sim.Clearance(2.0) + sim.mover_position(0).x();
    if (sim.scan_ready()) sink += sim.TakeScan().ranges[0];
  }
  // A new contact episode with a mover appends to a reserved list; none may reallocate.
  EXPECT_LE(sim.contacts().movers.size(), 16u);
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace depbench::sim
