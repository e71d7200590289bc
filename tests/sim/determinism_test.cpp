// Same scenario and seed: the same state bit for bit; another seed: another state when
// noise is on.
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "sim/simulation.h"
#include "tests/sim/sim_test_util.h"

namespace depbench::sim {
namespace {

// A room with obstacles, traction drive, every noise source on.
Scenario NoisyScenario() {
  Scenario s;
  s.name = "determinism";
  s.world.obstacles.push_back(testing::SquareRoom(Vec2(0.0, 0.0), 4.0));
  s.world.obstacles.push_back(Circle{Vec2(2.0, 1.0), 0.4});
  s.world.obstacles.push_back(Box{Vec2(-1.5, 2.0), Vec2(1.0, 0.5), 0.3});
  s.lidar.dropout = 0.05;
  s.odometry.tick_noise = 0.05;
  return s;
}

// Drives a fixed wheel command pattern that turns, runs into things and backs off.
std::uint64_t RunAndHash(const Scenario& s, std::uint64_t seed, int steps,
                         std::uint64_t* scan_hash = nullptr) {
  Simulation sim(s, seed);
  std::uint64_t scans = 0;
  for (int k = 0; k < steps; ++k) {
    if (k % 10 == 0) {
      const double t = sim.time();
      sim.SetWheelSetpoints({2.0 + 1.5 * std::sin(0.7 * t), 2.0 + 1.5 * std::cos(0.4 * t)});
    }
    sim.Step();
    if (sim.scan_ready()) {
      for (double r : sim.TakeScan().ranges) scans = scans * 31 + static_cast<std::uint64_t>(r * 1e6);
    }
  }
  EXPECT_TRUE(sim.StateFinite());
  if (scan_hash) *scan_hash = scans;
  return sim.StateHash();
}

TEST(Determinism, SameSeedSameHash) {
  const Scenario s = NoisyScenario();
  std::uint64_t scans_a = 0, scans_b = 0;
  const std::uint64_t a = RunAndHash(s, 42, 4000, &scans_a);
  const std::uint64_t b = RunAndHash(s, 42, 4000, &scans_b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(scans_a, scans_b);
}

TEST(Determinism, OtherSeedOtherHashWithNoise) {
  const Scenario s = NoisyScenario();
  std::uint64_t scans_a = 0, scans_b = 0;
  EXPECT_NE(RunAndHash(s, 42, 4000, &scans_a), RunAndHash(s, 43, 4000, &scans_b));
  EXPECT_NE(scans_a, scans_b);
}

TEST(Determinism, SeedDoesNotMatterWithoutNoise) {
  Scenario s = NoisyScenario();
  s.lidar.noise_a = s.lidar.noise_b = s.lidar.dropout = 0.0;
  s.odometry.tick_noise = 0.0;
  EXPECT_EQ(RunAndHash(s, 42, 2000), RunAndHash(s, 43, 2000));
}

TEST(Determinism, HashChangesAsTheStateMoves) {
  const Scenario s = NoisyScenario();
  Simulation sim(s, 1);
  const std::uint64_t h0 = sim.StateHash();
  EXPECT_EQ(h0, sim.StateHash());  // a pure function of the state
  sim.SetWheelSetpoints({1.0, 1.0});
  sim.Step();
  EXPECT_NE(h0, sim.StateHash());
}

TEST(Simulation, NonFiniteSetpointIsRefused) {
  const Scenario s = NoisyScenario();
  Simulation sim(s, 1);
  EXPECT_THROW(sim.SetWheelSetpoints({std::nan(""), 0.0}), std::invalid_argument);
  EXPECT_TRUE(sim.StateFinite());
}

TEST(Simulation, ModelRefusesAnOdometryRateAboveThePhysicsRate) {
  Scenario s = NoisyScenario();
  s.odometry.rate_hz = 400.0;  // physics runs at 200 Hz
  try {
    Simulation sim(s, 1);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("odometry.rate_hz"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace depbench::sim
