// LiDAR: analytic ranges, beam layout, timing of the rotating acquisition, limits, noise.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "planners/scan.h"
#include "sim/simulation.h"
#include "tests/sim/sim_test_util.h"

namespace depbench::sim {
namespace {

using planners::kNoReturn;
using testing::QuietScenario;
using testing::SquareRoom;

constexpr double kPi = std::numbers::pi;
// Ranges come from Box2D's float ray casts: about 1e-6 relative.
constexpr double kRangeTol = 1e-4;  // m

// Distance from the centre of a square of inner half-size h to its wall along angle a.
double SquareRange(double h, double a) { return h / std::max(std::abs(std::cos(a)), std::abs(std::sin(a))); }

// Steps until the first revolution completes and returns it.
const planners::Scan& FirstScan(Simulation& sim) {
  while (!sim.scan_ready()) sim.Step();
  return sim.TakeScan();
}

TEST(Lidar, BeamLayoutAndStamp) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.world.obstacles.push_back(SquareRoom(Vec2(0.35, 0.0), 5.0));
  Simulation sim(s, 1);
  EXPECT_FALSE(sim.scan_ready());
  const planners::Scan& scan = FirstScan(sim);
  ASSERT_EQ(scan.size(), 360u);
  EXPECT_EQ(scan.angles[0], 0.0);
  EXPECT_NEAR(scan.angles[90], 0.5 * kPi, 1e-12);   // CCW: beam 90 looks left
  EXPECT_NEAR(scan.angles[180], kPi, 1e-12);        // wrapped to (-pi, pi]: +pi
  EXPECT_NEAR(scan.angles[270], -0.5 * kPi, 1e-12);
  EXPECT_NEAR(scan.angles[359], -kPi / 180.0, 1e-12);
  EXPECT_EQ(scan.range_min, 0.15);
  EXPECT_EQ(scan.range_max, 12.0);
  // The last beam is taken at (359 + 0.5) / 360 of a 1 / 5.5 s turn: 0.18156566 s, in the
  // step ending at 0.185 s.
  EXPECT_NEAR(scan.stamp_s, 359.5 / 360.0 / 5.5, 1e-12);
  EXPECT_NEAR(sim.time(), 0.185, 1e-12);
  EXPECT_FALSE(sim.scan_ready());  // TakeScan cleared it
}

TEST(Lidar, SquareRoomRangesFromTheSensorAtItsCentre) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  // The LiDAR sits 0.35 m ahead of the axle: put the axle at x = -0.35 so the sensor is at
  // the room's centre (0, 0); inner faces 5 m away on each side.
  s.start = Pose2{-0.35, 0.0, 0.0};
  s.world.obstacles.push_back(SquareRoom(Vec2(0.0, 0.0), 5.0));
  Simulation sim(s, 1);
  const planners::Scan& scan = FirstScan(sim);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    EXPECT_NEAR(scan.ranges[i], SquareRange(5.0, scan.angles[i]), kRangeTol) << "beam " << i;
  }
  EXPECT_NEAR(scan.ranges[0], 5.0, kRangeTol);
  EXPECT_NEAR(scan.ranges[45], 5.0 * std::sqrt(2.0), kRangeTol);  // into the corner
}

TEST(Lidar, CircleAheadIncludesTheMountOffset) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.world.obstacles.push_back(Circle{Vec2(3.0, 0.0), 0.5});
  Simulation sim(s, 1);
  const planners::Scan& scan = FirstScan(sim);
  // Straight ahead: 3 - 0.5 (radius) - 0.35 (mount) = 2.15 m.
  EXPECT_NEAR(scan.ranges[0], 2.15, kRangeTol);
  // Beam at angle a from the sensor, circle centre c = 2.65 m ahead:
  // d = c cos a - sqrt(r^2 - c^2 sin^2 a); at 5 degrees 2.639916 - 0.443459 = 2.196457 m.
  EXPECT_NEAR(scan.ranges[5], 2.196457, kRangeTol);
  EXPECT_NEAR(scan.ranges[355], 2.196457, kRangeTol);  // symmetric
  for (int deg = -10; deg <= 10; ++deg) {
    const double a = deg * kPi / 180.0;
    const double c = 2.65;
    const double expected = c * std::cos(a) - std::sqrt(0.25 - c * c * std::sin(a) * std::sin(a));
    EXPECT_NEAR(scan.ranges[static_cast<std::size_t>((deg + 360) % 360)], expected, kRangeTol)
        << deg;
  }
  // The circle subtends asin(0.5 / 2.65) = 10.88 degrees: beam 11 and beyond see nothing.
  EXPECT_EQ(scan.ranges[11], kNoReturn);
  EXPECT_EQ(scan.ranges[349], kNoReturn);
  EXPECT_EQ(scan.ranges[180], kNoReturn);  // the robot's own body is not seen
}

TEST(Lidar, NoReturnOutsideTheRangeLimits) {
  Scenario far = QuietScenario(DriveModel::kIdeal);
  far.world.obstacles.push_back(Circle{Vec2(13.0, 0.0), 0.5});  // 12.15 m from the sensor
  Simulation sim_far(far, 1);
  EXPECT_EQ(FirstScan(sim_far).ranges[0], kNoReturn);

  Scenario inside_max = QuietScenario(DriveModel::kIdeal);
  inside_max.world.obstacles.push_back(Circle{Vec2(12.8, 0.0), 0.5});  // 11.95 m
  Simulation sim_in(inside_max, 1);
  EXPECT_NEAR(FirstScan(sim_in).ranges[0], 11.95, kRangeTol);

  Scenario near = QuietScenario(DriveModel::kIdeal);
  near.lidar.range_min = 0.5;
  near.world.obstacles.push_back(Circle{Vec2(1.25, 0.0), 0.5});  // 0.40 m from the sensor
  Simulation sim_near(near, 1);
  const planners::Scan& scan = FirstScan(sim_near);
  EXPECT_EQ(scan.ranges[0], kNoReturn);
  EXPECT_EQ(scan.range_min, 0.5);
}

// Spinning at omega about the sensor (mounted on the axle centre for this test), beam i is
// taken at t_i = (i + 0.5) / (360 * 5.5) s, when the heading is omega t_i: its world angle
// is omega t_i + a_i. The instantaneous mode takes every beam at the turn's end, 1 / 5.5 s.
class LidarSpinning : public ::testing::TestWithParam<bool> {};

TEST_P(LidarSpinning, BeamsShiftByTheHeadingAtTheirOwnTime) {
  const bool rotating = GetParam();
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.robot.geometry.lidar_mount = Pose2{0.0, 0.0, 0.0};
  s.lidar.rotating = rotating;
  s.world.obstacles.push_back(SquareRoom(Vec2(0.0, 0.0), 5.0));
  Simulation sim(s, 1);
  sim.SetWheelSetpoints({-2.0, 2.0});
  const double omega = 0.15 * 4.0 / 0.7;  // 0.857143 rad/s
  const planners::Scan& scan = FirstScan(sim);
  const double t_end = 1.0 / 5.5;
  EXPECT_NEAR(scan.stamp_s, rotating ? 359.5 / 360.0 * t_end : t_end, 1e-12);
  double max_mode_difference = 0.0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double t_beam = (static_cast<double>(i) + 0.5) / 360.0 * t_end;
    const double rotating_range = SquareRange(5.0, omega * t_beam + scan.angles[i]);
    const double instant_range = SquareRange(5.0, omega * t_end + scan.angles[i]);
    EXPECT_NEAR(scan.ranges[i], rotating ? rotating_range : instant_range, 5e-4) << "beam " << i;
    max_mode_difference = std::max(max_mode_difference, std::abs(rotating_range - instant_range));
  }
  // The two timings differ by up to 0.156 rad of heading here: the test can tell them apart.
  EXPECT_GT(max_mode_difference, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Modes, LidarSpinning, ::testing::Values(true, false));

TEST(Lidar, ConsecutiveScansComeOncePerRevolution) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.world.obstacles.push_back(SquareRoom(Vec2(0.0, 0.0), 5.0));
  Simulation sim(s, 1);
  int scans = 0;
  double last_stamp = 0.0;
  while (sim.time() < 10.0 - 1e-9) {
    sim.Step();
    if (sim.scan_ready()) {
      const double stamp = sim.TakeScan().stamp_s;
      if (scans > 0) {
        EXPECT_NEAR(stamp - last_stamp, 1.0 / 5.5, 1e-9);
      }
      last_stamp = stamp;
      ++scans;
    }
  }
  // Revolution k ends its last beam at (k + 359.5 / 360) / 5.5 s <= 10 s: k = 0..54.
  EXPECT_EQ(scans, 55);
}

TEST(Lidar, RangeNoiseHasTheConfiguredSigma) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.start = Pose2{-0.35, 0.0, 0.0};
  s.world.obstacles.push_back(SquareRoom(Vec2(0.0, 0.0), 5.0));
  s.lidar.noise_a = 0.01;
  s.lidar.noise_b = 0.01;  // sigma from 0.06 m (5 m) to 0.08 m (7.07 m)
  Simulation sim(s, 3);
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (int k = 0; k < 50; ++k) {
    const planners::Scan& scan = FirstScan(sim);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      ASSERT_NE(scan.ranges[i], kNoReturn);
      const double d = SquareRange(5.0, scan.angles[i]);
      const double z = (scan.ranges[i] - d) / (0.01 + 0.01 * d);
      sum += z;
      sum_sq += z * z;
      ++n;
    }
  }
  // 18000 standardised errors: mean 0 +/- 4 / sqrt(n) = 0.03, variance 1 +/- 5 sqrt(2 / n) = 0.053.
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(sum_sq / n - mean * mean, 1.0, 0.053);
}

TEST(Lidar, DropoutRateMatchesItsProbability) {
  Scenario s = QuietScenario(DriveModel::kIdeal);
  s.world.obstacles.push_back(SquareRoom(Vec2(0.0, 0.0), 5.0));
  s.lidar.dropout = 0.25;
  Simulation sim(s, 4);
  int dropped = 0, n = 0;
  for (int k = 0; k < 50; ++k) {
    const planners::Scan& scan = FirstScan(sim);
    for (double r : scan.ranges) {
      dropped += r == kNoReturn ? 1 : 0;
      ++n;
    }
  }
  // p = 0.25 over 18000 beams: sigma sqrt(0.25 * 0.75 / 18000) = 0.0032; 5 sigma = 0.016.
  EXPECT_NEAR(static_cast<double>(dropped) / n, 0.25, 0.016);
}

}  // namespace
}  // namespace depbench::sim
