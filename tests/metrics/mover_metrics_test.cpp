// The moving-obstacle metrics against values computed by hand on a hand-made record, and
// a run with movers through run.json, movers.csv and back.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "report/metrics.h"
#include "report/run_json.h"
#include "sim/runner.h"
#include "tests/common/test_dir.h"

namespace depbench::report {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

sim::Scenario TwoMovers() {
  sim::Scenario s;
  s.name = "movers";
  s.world.bounds = std::pair{Vec2(-6, -6), Vec2(6, 6)};
  s.start = Pose2{0, 0, 0};
  s.goal = Pose2{4, 0, 0};
  sim::MovingObstacle m;
  m.motion = sim::MoverMotion::kWaypoints;
  m.path = {Vec2(3, 3), Vec2(3, -3)};
  m.speeds = {1.0};
  s.world.movers = {m, m};
  return s;
}

// Five samples 0.5 s apart along +x, 0.1 m each (L = 0.4 m). Distances to the two movers:
//   mover 0: 1.0  0.4  0.3  0.6  2.0
//   mover 1: 0.8  0.9  0.44 0.5  0.1
//   nearest: 0.8  0.4  0.3  0.5  0.1
sim::RunRecord Record() {
  sim::RunRecord r;
  r.outcome = sim::Outcome::kCollision;
  const double d0[] = {1.0, 0.4, 0.3, 0.6, 2.0};
  const double d1[] = {0.8, 0.9, 0.44, 0.5, 0.1};
  r.mover_count = 2;
  for (int i = 0; i < 5; ++i) {
    sim::TrajectorySample s;
    s.t = 0.5 * i;
    s.truth = Pose2{0.1 * i, 0.0, 0.0};
    s.odom = s.truth;
    r.trajectory.push_back(s);
    r.mover_track.push_back({Vec2(3, 1), d0[i]});
    r.mover_track.push_back({Vec2(2, -1), d1[i]});
  }
  r.sim_time_s = 2.0;
  r.contacts.count = 3;  // one static obstacle, then the two movers
  sim::MoverContact a;
  a.mover = 1;
  a.time = 1.5;
  a.robot_struck = true;
  sim::MoverContact b = a;
  b.mover = 0;
  b.time = 2.0;
  b.robot_struck = false;
  r.contacts.movers = {a, b};
  return r;
}

TEST(MoverMetrics, ByHand) {
  const RunMetrics m = ComputeRunMetrics(TwoMovers(), Record());
  EXPECT_EQ(m.movers, 2);
  EXPECT_NEAR(m.path_length_m, 0.4, 1e-12);
  EXPECT_NEAR(m.min_mover_distance_m, 0.1, 1e-15);
  // Nearest within 0.45 m at samples 1 (0.4), 2 (0.3) and 4 (0.1): three intervals of 0.5 s.
  EXPECT_NEAR(m.time_near_movers_s, 1.5, 1e-12);
  EXPECT_NEAR(m.mover_danger_radius_m, 0.45, 0.0);
  EXPECT_EQ(m.mover_collisions, 2);
  EXPECT_EQ(m.mover_collisions_by_robot, 1);
  // n / (L / 1000 m): 3 / 0.0004 and 2 / 0.0004 per km.
  EXPECT_NEAR(m.collisions_per_km, 7500.0, 1e-9);
  EXPECT_NEAR(m.mover_collisions_per_km, 5000.0, 1e-9);
  const nlohmann::json j = ToJson(m);
  EXPECT_EQ(j.at("mover_collisions").get<int>(), 2);
  EXPECT_NEAR(j.at("time_near_movers_s").get<double>(), 1.5, 1e-12);
}

TEST(MoverMetrics, ClosestApproachPerMoverIsTheFirstMinimum) {
  sim::RunRecord r = Record();
  r.mover_track[3 * 2 + 0].distance = 0.3;  // mover 0 at 0.3 m again at sample 3
  const std::vector<MoverApproach> a = ClosestApproaches(r);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0].distance_m, 0.3, 0.0);
  EXPECT_NEAR(a[0].t_s, 1.0, 0.0);  // sample 2, not 3
  EXPECT_EQ(a[0].sample, 2u);
  EXPECT_NEAR(a[1].distance_m, 0.1, 0.0);
  EXPECT_EQ(a[1].sample, 4u);
}

TEST(MoverMetrics, EdgeCases) {
  // No path: collisions per km are 0 without collisions and +inf (null) with some.
  sim::RunRecord r = Record();
  for (sim::TrajectorySample& s : r.trajectory) s.truth = Pose2{0, 0, 0};
  RunMetrics m = ComputeRunMetrics(TwoMovers(), r);
  EXPECT_EQ(m.collisions_per_km, kInf);
  EXPECT_TRUE(ToJson(m).at("collisions_per_km").is_null());
  r.contacts = {};
  m = ComputeRunMetrics(TwoMovers(), r);
  EXPECT_EQ(m.collisions_per_km, 0.0);
  EXPECT_EQ(m.mover_collisions_per_km, 0.0);
  // A world without movers writes none of the mover keys (its run.json keeps its bytes).
  sim::Scenario still = TwoMovers();
  still.world.movers.clear();
  sim::RunRecord plain = Record();
  plain.mover_count = 0;
  plain.mover_track.clear();
  const nlohmann::json j = ToJson(ComputeRunMetrics(still, plain));
  for (const char* key : {"movers", "min_mover_distance_m", "time_near_movers_s",
                          "mover_collisions", "collisions_per_km"}) {
    EXPECT_FALSE(j.contains(key)) << key;
  }
}

class MoverRunFiles : public depbench::test::FreshDirTest {
 protected:
  MoverRunFiles() : FreshDirTest("depbench_movers") {}
};

// A cart crossing in front of the robot, read back from its files: the track, the contacts
// and the metrics computed from them are what the run had.
TEST_F(MoverRunFiles, RunJsonAndMoversCsvRoundTrip) {
  sim::Scenario s = TwoMovers();
  s.world.movers.resize(1);
  s.world.movers[0].shape.kind = sim::MoverShape::Kind::kBox;
  s.world.movers[0].shape.size = Vec2(0.6, 1.0);
  s.world.movers[0].path = {Vec2(2, -3), Vec2(2, 3)};
  s.world.movers[0].speeds = {0.6};
  s.world.movers[0].phase = 1.0;
  s.limits.time_limit = 30.0;
  s.limits.stop_on_collision = false;
  s.planner = "direct";
  ASSERT_TRUE(s.Validate(nullptr));
  const sim::RunRecord rec = sim::RunEpisode(s, "direct", {}, 1);
  ASSERT_EQ(rec.mover_count, 1);
  ASSERT_EQ(rec.mover_track.size(), rec.trajectory.size());
  ASSERT_FALSE(rec.contacts.movers.empty());  // the direct planner drives into the cart
  const RunMetrics m = ComputeRunMetrics(s, rec);
  std::string error;
  ASSERT_TRUE(WriteRunDirectory(dir_.string(), s, rec, m, nullptr, RunFiles{}, &error)) << error;
  ASSERT_TRUE(std::filesystem::exists(dir_ / "movers.csv"));
  sim::Scenario back_s;
  sim::RunRecord back;
  ASSERT_TRUE(ReadRunDirectory((dir_ / "run.json").string(), &back_s, &back, &error)) << error;
  ASSERT_EQ(back_s.world.movers.size(), 1u);
  EXPECT_EQ(back_s.world.movers[0].phase, 1.0);
  ASSERT_EQ(back.mover_count, 1);
  ASSERT_EQ(back.mover_track.size(), rec.mover_track.size());
  for (std::size_t i = 0; i < rec.mover_track.size(); ++i) {
    // %.9g: nine significant digits.
    EXPECT_NEAR(back.mover_track[i].position.x(), rec.mover_track[i].position.x(), 1e-8);
    EXPECT_NEAR(back.mover_track[i].distance, rec.mover_track[i].distance, 1e-8);
  }
  ASSERT_EQ(back.contacts.movers.size(), rec.contacts.movers.size());
  EXPECT_EQ(back.contacts.movers[0].robot_struck, rec.contacts.movers[0].robot_struck);
  EXPECT_DOUBLE_EQ(back.contacts.movers[0].time, rec.contacts.movers[0].time);
  const RunMetrics mb = ComputeRunMetrics(back_s, back);
  EXPECT_NEAR(mb.min_mover_distance_m, m.min_mover_distance_m, 1e-8);
  EXPECT_EQ(mb.mover_collisions, m.mover_collisions);
  const nlohmann::json run = RunToJson(s, rec, m, nullptr);
  EXPECT_EQ(run.at("movers").at(0).at("contacts").at(0).at("struck_by"),
            rec.contacts.movers[0].robot_struck ? "robot" : "mover");
  EXPECT_EQ(run.at("config").at("world").at("movers").at(0).at("motion"), "waypoints");
  // Stopping at the first contact names the mover and who struck whom.
  s.limits.stop_on_collision = true;
  const sim::RunRecord stopped = sim::RunEpisode(s, "direct", {}, 1);
  EXPECT_EQ(stopped.outcome, sim::Outcome::kCollision);
  const std::string who = rec.contacts.movers[0].robot_struck ? "the robot drove into it"
                                                              : "it drove into the robot";
  EXPECT_EQ(stopped.message.rfind("collision with moving obstacle 0 (mover0) at ", 0), 0u)
      << stopped.message;
  EXPECT_NE(stopped.message.find(who), std::string::npos) << stopped.message;
}

}  // namespace
}  // namespace depbench::report
