// Encoders and dead reckoning, Eq. (12).
#include <cmath>
#include <cstdlib>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/simulation.h"
#include "tests/sim/sim_test_util.h"

namespace depbench::sim {
namespace {

using testing::QuietScenario;
using testing::RunFor;

// One tick of wheel travel: 2 pi r / 1024 = 2 pi 0.15 / 1024 = 0.00092 m.
constexpr double kTick = 2.0 * std::numbers::pi * 0.15 / 1024.0;

TEST(Encoders, TicksAreTheFloorOfTheWheelTurns) {
  const Scenario s = QuietScenario(DriveModel::kIdeal);
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({2.0, -2.0});
  RunFor(sim, s, 5.0);
  // 2 rad/s * 5 s = 10 rad = 1.591549 turns = 1629.75 ticks: floor -> 1629, and -1630 backwards.
  EXPECT_EQ(sim.left_ticks(), 1629);
  EXPECT_EQ(sim.right_ticks(), -1630);
}

TEST(Odometry, EqualsTruthOnAStraightLineInIdealDrive) {
  const Scenario s = QuietScenario(DriveModel::kIdeal);
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({2.5, 2.5});
  RunFor(sim, s, 4.0);  // 4 s is an odometry update time (50 Hz)
  const Pose2 truth = sim.true_pose(), odo = sim.odometry_pose();
  EXPECT_NEAR(truth.x, 1.5, 2e-4);  // 0.15 * 2.5 * 4
  EXPECT_NEAR(odo.x, truth.x, kTick);
  EXPECT_NEAR(odo.y, truth.y, 1e-9);
  EXPECT_NEAR(odo.theta, 0.0, 1e-12);
}

TEST(Odometry, EqualsTruthWhenSpinningInPlace) {
  const Scenario s = QuietScenario(DriveModel::kIdeal);
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({-1.5, 1.5});
  RunFor(sim, s, 3.0);
  // Heading error from two wheels each within one tick: 2 kTick / track.
  EXPECT_NEAR(planners::WrapAngle(sim.odometry_pose().theta - sim.true_pose().theta), 0.0,
              2.0 * kTick / 0.7 + 2e-4);
  EXPECT_NEAR(sim.odometry_pose().x, 0.0, kTick);
  // Yaw rate of the last 20 ms update: 0.15 * 3 / 0.7 = 0.642857 rad/s, to one tick per
  // wheel over the update (2 kTick / 0.7 / 0.02 s = 0.13 rad/s).
  EXPECT_NEAR(sim.odometry_yaw_rate(), 0.15 * 3.0 / 0.7, 2.0 * kTick / 0.7 / 0.02);
}

TEST(Odometry, FollowsAnArcWithEulerError) {
  const Scenario s = QuietScenario(DriveModel::kIdeal);
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({1.0, 2.0});
  RunFor(sim, s, 10.0);
  const Pose2 truth = sim.true_pose(), odo = sim.odometry_pose();
  // Eq. (12) steps along the old heading: per 20 ms update the chord misses the arc by about
  // ds dtheta / 2 sideways (4.5 mm * 4.3 mrad / 2 = 1e-5 m), so over 500 updates a few mm.
  EXPECT_LT(std::hypot(odo.x - truth.x, odo.y - truth.y), 0.01);
  EXPECT_NEAR(odo.theta, truth.theta, 2.0 * kTick / 0.7 + 2e-4);
}

TEST(Odometry, NominalWheelRadiusScalesTheDistance) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.odometry.wheel_radius = 0.1515;  // believes 1 % larger wheels than the true 0.15 m
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({2.0, 2.0});
  RunFor(sim, s, 5.0);
  EXPECT_NEAR(sim.true_pose().x, 1.5, 2e-4);
  EXPECT_NEAR(sim.odometry_pose().x, 1.01 * 1.5, 1.01 * kTick);  // 1.515 m
}

TEST(Odometry, NominalTrackScalesTheTurn) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.odometry.axle_track = 0.77;  // 10 % wider than the true 0.70 m
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({-1.0, 1.0});
  RunFor(sim, s, 2.0);
  // True turn 0.857143 rad; odometry divides the same wheel travel by 0.77: 0.779221 rad.
  EXPECT_NEAR(sim.true_pose().theta, 0.857143, 2e-4);
  EXPECT_NEAR(sim.odometry_pose().theta, 0.857143 * 0.7 / 0.77, 2.0 * kTick / 0.77);
}

TEST(Odometry, StartsAtTheScenarioStart) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.start = Pose2{1.0, -2.0, 0.5 * std::numbers::pi};
  Simulation sim(s, 1);
  EXPECT_EQ(sim.odometry_pose().x, 1.0);
  EXPECT_EQ(sim.odometry_pose().y, -2.0);
  sim.SetWheelSetpoints({2.0, 2.0});
  RunFor(sim, s, 1.0);
  // Facing +y: 0.3 m along y.
  EXPECT_NEAR(sim.odometry_pose().y, -2.0 + 0.3, kTick);
  EXPECT_NEAR(sim.true_pose().y, -2.0 + 0.3, 2e-4);
  EXPECT_NEAR(sim.odometry_pose().x, 1.0, 1e-9);
}

TEST(Odometry, DriftsWhenTheWheelsSlipAgainstAWall) {
  Scenario s = QuietScenario(DriveModel::kTraction);
  s.robot.wheel_max_accel = 8.0;
  // A block whose face is at x = 1.5: the body's front (0.65 m ahead of the axle) meets it
  // after 0.85 m.
  s.world.obstacles.push_back(Box{Vec2(2.0, 0.0), Vec2(1.0, 4.0), 0.0});
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({3.0, 3.0});
  RunFor(sim, s, 8.0);
  EXPECT_TRUE(sim.in_contact());
  EXPECT_LT(sim.true_pose().x, 0.86);
  EXPECT_GT(sim.true_pose().x, 0.83);
  // The wheels kept turning at 3 rad/s: 8 s less the 0.375 s ramp is about 3.5 m of rim
  // travel, all of it counted by the encoders.
  EXPECT_DOUBLE_EQ(sim.wheels().left_speed, 3.0);
  EXPECT_GT(sim.odometry_pose().x, 3.0);
  EXPECT_GT(sim.odometry_pose().x, 3.0 * sim.true_pose().x);
}

TEST(Encoders, TickNoiseMiscountsAtTheConfiguredRate) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.odometry.tick_noise = 0.2;  // per wheel per update
  Simulation sim(s, 7);
  // Standing still, every tick change is a miscount. 5000 updates (4 steps each at 50 Hz):
  // expected 1000 per wheel, sigma sqrt(5000 * 0.2 * 0.8) = 28.
  int changes = 0;
  std::int64_t last = sim.left_ticks();
  for (int update = 0; update < 5000; ++update) {
    testing::RunSteps(sim, 4);
    if (sim.left_ticks() != last) ++changes;
    EXPECT_LE(std::abs(sim.left_ticks() - last), 1);
    last = sim.left_ticks();
  }
  EXPECT_NEAR(changes, 1000, 5 * 28);
  EXPECT_EQ(sim.true_pose().x, 0.0);
}

TEST(Encoders, NoTickNoiseMeansNoMiscounts) {
  const Scenario s = QuietScenario(DriveModel::kIdeal);
  Simulation sim(s, 7);
  RunFor(sim, s, 10.0);
  EXPECT_EQ(sim.left_ticks(), 0);
  EXPECT_EQ(sim.right_ticks(), 0);
}

}  // namespace
}  // namespace depbench::sim
