// The difficulty metrics (Perille et al. 2020) against values computed by hand on tiny worlds
// whose C-space cells line up with the walls, so every ray length is a sum of cell edges.
#include "report/difficulty.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace depbench::report {
namespace {

using sim::Scenario;

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt2 = std::sqrt(2.0);

// A corridor along x between two boxes whose faces are at y = +-1.01, in bounds
// [-1.025, 6.025] x [-1.475, 1.475]. With 0.05 m cells the cell centres are at x = -1 + 0.05 i
// and y = -1.45 + 0.05 j, so y = 0 and x = 0, 1, ..., 5 are centres. With r = 0.4 a centre at
// |y| = 0.60 is 0.41 from a face (free) and one at 0.65 is 0.36 (blocked): the free band ends
// at |y| = 0.625, the edge between them.
Scenario Corridor(bool south_wall = true) {
  Scenario s;
  s.name = "corridor";
  s.world.bounds = std::pair{Vec2(-1.025, -1.475), Vec2(6.025, 1.475)};
  s.world.obstacles.push_back(sim::Box{Vec2(2.5, 1.2425), Vec2(7.05, 0.465), 0.0});
  if (south_wall) s.world.obstacles.push_back(sim::Box{Vec2(2.5, -1.2425), Vec2(7.05, 0.465), 0.0});
  s.start = Pose2{0, 0, 0};
  s.goal = Pose2{5, 0, 0};
  return s;
}

Difficulty Compute(const Scenario& s, const std::vector<Vec2>& path, double spacing) {
  DifficultyConfig config;
  config.path_spacing = spacing;
  Difficulty d;
  std::string error;
  EXPECT_TRUE(ComputeDifficulty(s, path, ShortestPathConfig{}, config, &d, &error)) << error;
  return d;
}

TEST(Difficulty, CorridorByHand) {
  // Samples every metre: x = 0, 1, 2, 3, 4, 5.
  const Difficulty d = Compute(Corridor(), {Vec2(0, 0), Vec2(5, 0)}, 1.0);
  EXPECT_EQ(d.samples, 6);
  // Distance: 1.01 to a face less r = 0.4: 0.61 at every sample.
  EXPECT_NEAR(d.distance_to_closest_obstacle_m, 0.61, 1e-12);
  // Rays from (x, 0): east 6.025 - x and west x + 1.025 to the bounds (7.05 together), north
  // and south 0.625 to the blocked band, the four diagonals 0.625 sqrt(2) (through cell
  // corners, stopped at the corner of the first blocked row). Mean (7.05 + 1.25 +
  // 2.5 sqrt(2)) / 8 = 1.479442, the same at every sample.
  EXPECT_NEAR(d.average_visibility_m, (7.05 + 1.25 + 2.5 * kSqrt2) / 8.0, 1e-9);
  // Narrowest chord: across the corridor, 2 x 0.625 (along it 7.05, diagonally 1.767767).
  EXPECT_NEAR(d.characteristic_dimension_m, 1.25, 1e-9);
  // Within 0.72 m the rays at 63.4, 90 and 116.6 degrees reach the band (at 0.625 / sin 63.4
  // = 0.699 m and 0.625 m), the diagonals do not (0.884 m): two runs of three hits, one north
  // and one south, so 4 changes round the 16 directions.
  EXPECT_NEAR(d.dispersion, 4.0, 1e-12);
  EXPECT_NEAR(d.tortuosity, 1.0, 1e-12);
  EXPECT_NEAR(d.inflation_radius_m, 0.4, 1e-12);
  EXPECT_NEAR(d.cell_size_m, 0.05, 1e-12);
}

TEST(Difficulty, OneWallHalvesTheDispersionAndOpensTheSouth) {
  // Without the south wall the south rays run to the bound at y = -1.475.
  const Difficulty d = Compute(Corridor(false), {Vec2(0, 0), Vec2(5, 0)}, 1.0);
  EXPECT_NEAR(d.dispersion, 2.0, 1e-12);
  // South 1.475; south-east and south-west 1.475 sqrt(2) while inside the x bounds: from
  // x = 0 the south-west ray leaves through x = -1.025 first (1.025 sqrt(2)), from x = 5 the
  // south-east one through x = 6.025 (1.025 sqrt(2)); from x = 1..4 both reach y = -1.475.
  const double north = 0.625 + 2.0 * 0.625 * kSqrt2;
  const double inner = (7.05 + north + 1.475 + 2.0 * 1.475 * kSqrt2) / 8.0;
  const double end = (7.05 + north + 1.475 + (1.475 + 1.025) * kSqrt2) / 8.0;
  EXPECT_NEAR(d.average_visibility_m, (4.0 * inner + 2.0 * end) / 6.0, 1e-9);
  // Across: 0.625 + 1.475 = 2.1; diagonals: north-east + south-west at x = 0: (0.625 + 1.025)
  // sqrt(2) = 2.333; at x = 1..4: 2.1 sqrt(2) = 2.970; so the across chord (2.1) is the minimum.
  EXPECT_NEAR(d.characteristic_dimension_m, 2.1, 1e-9);
  // The nearest obstacle is still the north face: 0.61.
  EXPECT_NEAR(d.distance_to_closest_obstacle_m, 0.61, 1e-12);
}

TEST(Difficulty, OpenWorldRaysEndAtTheBounds) {
  // No obstacles, bounds [-2, 5] x [-2, 6], samples at the start (0, 0) and the goal (3, 4) of
  // an L-shaped path (0,0) -> (3,0) -> (3,4) of 7 m over a 5 m chord.
  Scenario s;
  s.name = "open";
  s.world.bounds = std::pair{Vec2(-2, -2), Vec2(5, 6)};
  s.start = Pose2{0, 0, 0};
  s.goal = Pose2{3, 4, 0};
  const Difficulty d = Compute(s, {Vec2(0, 0), Vec2(3, 0), Vec2(3, 4)}, 10.0);
  EXPECT_EQ(d.samples, 2);
  EXPECT_EQ(d.distance_to_closest_obstacle_m, kInf);
  EXPECT_NEAR(d.tortuosity, 7.0 / 5.0, 1e-12);
  // From (0, 0): E 5, W 2, N 6, S 2, NE 5 sqrt(2) (x bound first), NW, SW, SE 2 sqrt(2): sum
  // 15 + 11 sqrt(2). From (3, 4) the same sum by symmetry (E 2, W 5, N 2, S 6, SW 5 sqrt(2)).
  EXPECT_NEAR(d.average_visibility_m, (15.0 + 11.0 * kSqrt2) / 8.0, 1e-9);
  // Narrowest chord at both: NW + SE = 4 sqrt(2) = 5.657 (x: 7, y: 8, NE + SW: 7 sqrt(2)).
  EXPECT_NEAR(d.characteristic_dimension_m, 4.0 * kSqrt2, 1e-9);
  EXPECT_NEAR(d.dispersion, 0.0, 1e-12);  // nothing to hit
}

TEST(Difficulty, DisconnectedWorldHasNoMeans) {
  const Difficulty d = Compute(Corridor(), {}, 1.0);
  EXPECT_EQ(d.samples, 0);
  EXPECT_TRUE(std::isnan(d.average_visibility_m));
  EXPECT_TRUE(std::isnan(d.dispersion));
  EXPECT_EQ(d.tortuosity, kInf);
  const nlohmann::json j = ToJson(d);
  for (const DifficultyKey& k : DifficultyKeys()) EXPECT_TRUE(j[k.key].is_null()) << k.key;
  EXPECT_EQ(j["samples"], 0);
}

TEST(Difficulty, SamplesInBlockedCellsAreLeftOut) {
  // A path along y = 0.8 lies in blocked cells (0.21 from the north face): only its start,
  // at (0, 0), is in a free cell.
  const Difficulty d = Compute(Corridor(), {Vec2(0, 0), Vec2(0, 0.8), Vec2(5, 0.8)}, 1.0);
  EXPECT_EQ(d.samples, 1);
  EXPECT_NEAR(d.distance_to_closest_obstacle_m, 0.61, 1e-12);
}

TEST(Difficulty, OnTheShortestPathOfTheScenario) {
  // The corridor's shortest path is the straight line at y = 0, sampled every 0.05 m at cell
  // centres: the same per-sample values as CorridorByHand, 101 samples.
  Difficulty d;
  std::string error;
  ASSERT_TRUE(ComputeScenarioDifficulty(Corridor(), DifficultyConfig{}, nullptr, &d, &error)) << error;
  EXPECT_EQ(d.samples, 101);
  EXPECT_NEAR(d.distance_to_closest_obstacle_m, 0.61, 1e-9);
  EXPECT_NEAR(d.average_visibility_m, (7.05 + 1.25 + 2.5 * kSqrt2) / 8.0, 1e-9);
  EXPECT_NEAR(d.characteristic_dimension_m, 1.25, 1e-9);
  EXPECT_NEAR(d.dispersion, 4.0, 1e-12);
  EXPECT_NEAR(d.tortuosity, 1.0, 1e-12);
  // A cache gives the same numbers.
  const ShortestPathCache cache;
  Difficulty c;
  ASSERT_TRUE(ComputeScenarioDifficulty(Corridor(), DifficultyConfig{}, &cache, &c, &error));
  EXPECT_EQ(c.average_visibility_m, d.average_visibility_m);
  EXPECT_EQ(cache.size(), 1u);
  // The per-world memo of a suite gives them too, and one path for both.
  const DifficultyCache memo(cache);
  const Difficulty& m = memo.Get(Corridor());
  EXPECT_EQ(&m, &memo.Get(Corridor()));
  EXPECT_EQ(m.samples, 101);
  EXPECT_EQ(m.average_visibility_m, d.average_visibility_m);
  EXPECT_EQ(m.distance_to_closest_obstacle_m, d.distance_to_closest_obstacle_m);
  EXPECT_EQ(m.dispersion, d.dispersion);
  EXPECT_EQ(m.characteristic_dimension_m, d.characteristic_dimension_m);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(Difficulty, BadConfigIsAnError) {
  DifficultyConfig config;
  config.dispersion_radius = 0.0;
  std::string error;
  EXPECT_FALSE(config.Validate(&error));
  EXPECT_NE(error.find("dispersion_radius"), std::string::npos) << error;
  config = DifficultyConfig{};
  config.path_spacing = std::numeric_limits<double>::quiet_NaN();
  Difficulty d;
  EXPECT_FALSE(ComputeDifficulty(Corridor(), {Vec2(0, 0)}, ShortestPathConfig{}, config, &d, &error));
  EXPECT_NE(error.find("path_spacing"), std::string::npos) << error;
}

TEST(Difficulty, KeysAndDirections) {
  const std::vector<DifficultyKey>& keys = DifficultyKeys();
  ASSERT_EQ(keys.size(), 5u);
  EXPECT_STREQ(keys[0].key, "distance_to_closest_obstacle_m");
  EXPECT_FALSE(keys[0].higher_is_harder);
  EXPECT_TRUE(keys[2].higher_is_harder);  // dispersion
  EXPECT_TRUE(keys[4].higher_is_harder);  // tortuosity
}

}  // namespace
}  // namespace depbench::report
