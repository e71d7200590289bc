// suites/perf.h logic and the `depbench bench` JSON shape. No timing asserts (issue 7).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <limits>
#include <string>
#include <thread>
#include <variant>
#include <sys/wait.h>

#include "suites/perf.h"
#include "sim/runner.h"
#include "sim/scenario_io.h"

namespace depbench::suites {
namespace {

sim::Scenario Corridor() {
  sim::Scenario s;
  std::string error;
  EXPECT_TRUE(sim::LoadScenarioFile(
      std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/paper_4_2_corridor.yaml", &s, &error))
      << error;
  return s;
}

TEST(Perf, CpuModelIsTheFirstModelNameTrimmed) {
  EXPECT_EQ(CpuModelFromCpuinfo("processor\t: 0\nmodel name\t:  Intel(R) Xeon(R) X  \n"
                                "model name\t: Other\n"),
            "Intel(R) Xeon(R) X");
  EXPECT_EQ(CpuModelFromCpuinfo("processor\t: 0\nHardware\t: BCM2835\n"), "unknown");
  EXPECT_EQ(CpuModelFromCpuinfo(""), "unknown");
}

TEST(Perf, MedianOddEvenEmpty) {
  EXPECT_DOUBLE_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4.0, 1.0, 3.0, 2.0}), 2.5);  // (2 + 3) / 2
  EXPECT_DOUBLE_EQ(Median({}), 0.0);
}

TEST(Perf, WorkloadCountsStepsAndBeams) {
  sim::Scenario s = Corridor();
  sim::RunRecord r;
  r.steps = 2000;
  r.sim_time_s = 10.0;
  // Rotating, 360 beams at 5.5 Hz: 10 s * 5.5 * 360 = 19800 beams.
  BareWorkload w = WorkloadOf(s, r);
  EXPECT_EQ(w.steps, 2000);
  EXPECT_EQ(w.rays, 19800);
  // Not rotating: whole revolutions only, floor(10.1 * 5.5) = floor(55.55) = 55 -> 19800.
  s.lidar.rotating = false;
  r.sim_time_s = 10.1;
  EXPECT_EQ(WorkloadOf(s, r).rays, 55 * 360);
}

TEST(Perf, BareRaysStopAtTheCorridorWalls) {
  const sim::Scenario s = Corridor();
  BareWorld world(s);
  for (const sim::LidarCaster c : {sim::LidarCaster::kBox2d, sim::LidarCaster::kGrid}) {
    // Robot at (0, 0) heading +x, LiDAR 0.35 m ahead. Beam 0 (+x) meets the far wall's face
    // at x = 4.95 - 0.05: 4.90 - 0.35 = 4.55 m. Beam 90 (+y) meets the left wall's face at
    // y = 0.95 - 0.05 = 0.90 m. Beam 270 (-y): the right wall, 0.90 m.
    EXPECT_NEAR(world.CastRays(c, 0, 1), 4.55, 1e-4);
    EXPECT_NEAR(world.CastRays(c, 90, 1), 0.90, 1e-4);
    EXPECT_NEAR(world.CastRays(c, 270, 1), 0.90, 1e-4);
    // Beams wrap modulo 360: beam 360 is beam 0; two beams sum.
    EXPECT_NEAR(world.CastRays(c, 360, 1), 4.55, 1e-4);
    EXPECT_NEAR(world.CastRays(c, 89, 3), 3 * 0.90 + 2 * (0.90 / std::cos(std::numbers::pi / 180.0) - 0.90),
                1e-4);
  }
}

TEST(Perf, BareBodyFollowsTheTarget) {
  const sim::Scenario s = Corridor();
  BareWorld world(s);
  // 0.01 m ahead and 0.02 rad in one 5 ms step. The velocity is set to first order: the
  // origin misses by about |origin - com| * dtheta^2 / 2 = 0.2 * 0.0004 / 2 = 4e-5 m.
  world.SteerTo({0.01, 0.0, 0.02});
  world.Step();
  EXPECT_NEAR(world.pose().x, 0.01, 1e-4);
  EXPECT_NEAR(world.pose().y, 0.0, 1e-4);
  EXPECT_NEAR(world.pose().theta, 0.02, 1e-6);
}

TEST(Perf, ParallelRunsGiveTheSerialHashes) {
  sim::Scenario s = Corridor();
  s.limits.time_limit = 1.0;  // short runs: this checks results, not speed
  std::vector<std::uint64_t> serial, parallel;
  TimeParallelRuns(s, "dep", 7, 3, 1, &serial);
  TimeParallelRuns(s, "dep", 7, 3, 2, &parallel);
  ASSERT_EQ(serial.size(), 3u);
  EXPECT_EQ(serial, parallel);
  EXPECT_NE(serial[0], serial[1]);  // seeds 7 and 8 differ in noise
  EXPECT_EQ(serial[0], sim::RunEpisode(s, "dep", {}, 7).trajectory_hash);
}

TEST(Perf, FirstScanIsAFull360BeamScan) {
  const sim::Scenario s = Corridor();
  const planners::Scan scan = FirstScan(s, 1);
  ASSERT_EQ(scan.ranges.size(), 360u);
  // One revolution at 5.5 Hz ends at 1 / 5.5 = 0.1818 s; beam 359 at (359.5 / 360) of it.
  EXPECT_NEAR(scan.stamp_s, 359.5 / 360.0 / 5.5, 1e-9);
  // Beam 90 sees the left wall 0.90 m away, give or take the noise (0.002 + 1 % = 0.011 m).
  EXPECT_NEAR(scan.ranges[90], 0.90, 0.06);
}

TEST(Perf, ScalingWorldIsARoomOfObstaclesAtOnePerFourSquareMetres) {
  const sim::Scenario s = ScalingWorld(100, 1);
  ASSERT_EQ(s.world.obstacles.size(), 101u);  // the room, then the obstacles
  // 100 obstacles at one per 4 m^2: a 20 m x 20 m room, corners at +-10 m.
  const auto& room = std::get<sim::Wall>(s.world.obstacles[0]);
  EXPECT_EQ(room.points.front(), sim::Vec2(-10.0, -10.0));
  EXPECT_EQ(room.points[2], sim::Vec2(10.0, 10.0));
  int circles = 0;
  for (std::size_t i = 1; i < s.world.obstacles.size(); ++i) {
    circles += std::holds_alternative<sim::Circle>(s.world.obstacles[i]);
  }
  EXPECT_GT(circles, 30);  // about half circles, half boxes
  EXPECT_LT(circles, 70);
  EXPECT_EQ(ScalingWorld(100, 1).world.obstacles.size(), s.world.obstacles.size());
}

TEST(Perf, BothCastersSeeTheSameScan) {
  const sim::Scenario s = ScalingWorld(50, 2);
  BareWorld world(s);
  for (const double x : {0.3, -3.7, 5.1}) {
    const sim::Pose2 sensor{x, 0.45, 0.2};
    EXPECT_EQ(world.CastScan(sim::LidarCaster::kBox2d, sensor, 720),
              world.CastScan(sim::LidarCaster::kGrid, sensor, 720));
  }
}

TEST(Perf, JsonHasTheIssueKeys) {
  BenchFigures f;
  f.real_time_factor = 1200.0;
  f.overhead_ratio = 1.1;
  f.planner_median_us = {{"dep", 3.0}, {"vph", 12.0}};
  f.scan_ns_per_beam_box2d = 900.0;
  f.scan_ns_per_beam_grid = 150.0;
  f.parallel_speedup = 1.9;
  f.peak_rss_mb = 9.5;
  f.cpu_clock_floor_us = 1.25;
  f.machine.cores = 2;
  f.machine.cpu_model = "cpu";
  f.machine.kernel = "Linux";
  const nlohmann::json j = ToJson(f);
  EXPECT_DOUBLE_EQ(j.at("real_time_factor").get<double>(), 1200.0);
  EXPECT_DOUBLE_EQ(j.at("overhead_ratio").get<double>(), 1.1);
  EXPECT_DOUBLE_EQ(j.at("scan_ns_per_beam").at("box2d").get<double>(), 900.0);
  EXPECT_DOUBLE_EQ(j.at("scan_ns_per_beam").at("grid").get<double>(), 150.0);
  EXPECT_DOUBLE_EQ(j.at("planner_median_us").at("dep").get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j.at("planner_median_us").at("vph").get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(j.at("parallel_speedup").get<double>(), 1.9);
  EXPECT_EQ(j.at("cores").get<int>(), 2);
  EXPECT_DOUBLE_EQ(j.at("peak_rss_mb").get<double>(), 9.5);
  EXPECT_DOUBLE_EQ(j.at("detail").at("cpu_clock_floor_us").get<double>(), 1.25);
  EXPECT_EQ(j.at("machine").at("cpu").get<std::string>(), "cpu");
  EXPECT_EQ(j.at("machine").at("kernel").get<std::string>(), "Linux");
  f.overhead_ratio = std::numeric_limits<double>::infinity();  // JSON has no inf: 0
  EXPECT_DOUBLE_EQ(ToJson(f).at("overhead_ratio").get<double>(), 0.0);
}

TEST(Perf, CpuClockFloorIsAnEmptyIntervalOfTheThreadClock) {
  // Two reads back to back: the clock (nanosecond steps on Linux) advances while it is read,
  // and by far less than a millisecond.
  const double floor = CpuClockFloorMicros(101);
  EXPECT_GT(floor, 0.0);
  EXPECT_LT(floor, 1000.0);
  // It is the thread's CPU time, not the wall clock: 30 ms asleep cost almost none of it.
  const double c0 = sim::ThreadCpuMicros();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_LT(sim::ThreadCpuMicros() - c0, 15000.0);
}

TEST(Perf, BenchRefusesBadFlagsWithExit2) {
  const std::string cmd = std::string(DEPBENCH_CLI) + " bench --no-such-flag 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string bad = std::string(DEPBENCH_CLI) + " bench --scenario /nonexistent.yaml 2>/dev/null";
  const int status2 = std::system(bad.c_str());
  ASSERT_TRUE(WIFEXITED(status2));
  EXPECT_EQ(WEXITSTATUS(status2), 2);
}

}  // namespace
}  // namespace depbench::suites
