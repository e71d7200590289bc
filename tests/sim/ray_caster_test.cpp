// The grid caster against Box2D's b2World::RayCast, the reference: every beam of many scans
// from random sensor poses in every bundled scenario, generated clutter at several
// densities, the other generated families and a wall of sharp and shallow turns. The two
// must agree on every beam: the same "no return" beams and the same range to 1e-9 m (in
// fact the same float fraction, checked too).
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include "report/shortest_path.h"
#include "sim/internal/movers.h"
#include "sim/internal/ray_caster.h"
#include "sim/internal/world_builder.h"
#include "sim/rng.h"
#include "sim/scenario.h"
#include "suites/families.h"
#include "tests/sim/sim_test_util.h"

namespace depbench::sim {
namespace {

using testing::CastWorld;

struct Tally {
  int beams = 0;
  int hits = 0;
};

// `scans` scans of `beams` beams from random sensor poses inside `scenario`'s world bounds
// (at least 2 cm from every obstacle: within a circle's 1 cm contact skin Box2D's tree would
// start inside the skinned fixture and miss the circle, which no robot can do), range 12 m.
void CompareScans(const Scenario& scenario, int scans, int beams, std::uint64_t seed,
                  Tally* out) {
  CastWorld w(scenario.world);
  const report::ObstacleDistance distance(scenario);
  const auto [lo, hi] = WorldBounds(scenario);
  Rng rng(seed);
  Tally tally;
  constexpr double kRange = 12.0;
  for (int scan = 0; scan < scans; ++scan) {
    Vec2 origin;
    do {
      origin = Vec2(rng.Uniform(lo.x() - 1.0, hi.x() + 1.0), rng.Uniform(lo.y() - 1.0, hi.y() + 1.0));
    } while (distance.ToPoint(origin) < 0.02);
    const double heading = rng.Uniform(-std::numbers::pi, std::numbers::pi);
    const b2Vec2 p1(static_cast<float>(origin.x()), static_cast<float>(origin.y()));
    for (int i = 0; i < beams; ++i) {
      const double a = heading + 2.0 * std::numbers::pi * i / beams;
      const b2Vec2 p2(p1.x + static_cast<float>(kRange * std::cos(a)),
                      p1.y + static_cast<float>(kRange * std::sin(a)));
      float fb = -1.0f, fg = -1.0f;
      const bool hb = w.box2d->Cast(p1, p2, &fb);
      const bool hg = w.grid->Cast(p1, p2, &fg);
      ++tally.beams;
      ASSERT_EQ(hb, hg) << scenario.name << " scan " << scan << " beam " << i;
      if (!hb) continue;
      ++tally.hits;
      const double length = static_cast<double>((p2 - p1).Length());
      ASSERT_NEAR(static_cast<double>(fg) * length, static_cast<double>(fb) * length, 1e-9)
          << scenario.name << " scan " << scan << " beam " << i;
      ASSERT_EQ(fg, fb);
    }
  }
  *out = tally;
}

Tally Compare(const Scenario& scenario, int scans, int beams, std::uint64_t seed) {
  Tally t;
  CompareScans(scenario, scans, beams, seed, &t);
  return t;
}

TEST(RayCaster, GridMatchesBox2dOnEveryBundledScenario) {
  int files = 0;
  for (const Scenario& s : testing::BundledScenarios()) {
    const Tally t = Compare(s, 40, 360, 11 + files);
    EXPECT_GT(t.hits, t.beams / 4) << s.name;  // the walls are seen: the test compares ranges
    ++files;
  }
  EXPECT_EQ(files, 11);  // 7 bundled maps, 2 with movers, the wide Sec. 4.2 corridor, the office map
}

TEST(RayCaster, GridMatchesBox2dInGeneratedClutter) {
  // Denser and denser layouts over larger regions: 8 (the default), 30 and 120 obstacles.
  for (const int count : {8, 30, 120}) {
    suites::ClutterParams p;
    p.count = count;
    const double scale = std::sqrt(count / 8.0);
    p.region_x_max = 1.5 + 7.0 * scale;
    p.region_y_min = -2.5 * scale;
    p.region_y_max = 2.5 * scale;
    p.goal_x = p.region_x_max + 1.5;
    p.size_max = count > 8 ? 1.2 : 0.8;
    Scenario s;
    std::string error;
    ASSERT_TRUE(suites::BuildClutter(p, 3, &s, &error)) << error;
    const Tally t = Compare(s, 30, 720, 100 + count);
    EXPECT_GT(t.hits, t.beams / 10) << count;
  }
}

TEST(RayCaster, GridMatchesBox2dInTheOtherFamiliesAndOddWalls) {
  Scenario u, l;
  std::string error;
  ASSERT_TRUE(suites::BuildUShape({}, &u, &error)) << error;
  ASSERT_TRUE(suites::BuildLCorridor({}, &l, &error)) << error;
  EXPECT_GT(Compare(u, 30, 360, 5).hits, 0);
  EXPECT_GT(Compare(l, 30, 360, 6).hits, 0);
  // A zig-zag wall: a hairpin (bevel), right angles (mitre) and shallow turns (the disc
  // fillers), diagonal segments, plus polygons and circles.
  Scenario odd;
  odd.name = "odd";
  Wall zig;
  zig.thickness = 0.2;
  zig.points = {Vec2(-4, -3), Vec2(0, -3), Vec2(3, -2.95), Vec2(3, 2), Vec2(-2, 2.5), Vec2(-1.9, 2.52),
                Vec2(2, -1.5), Vec2(-3.5, 0.5), Vec2(-3.45, 0.49)};
  odd.world.obstacles.push_back(zig);
  odd.world.obstacles.push_back(testing::SquareRoom(Vec2(0, 0), 6.0));
  odd.world.obstacles.push_back(Polygon{{Vec2(4, 3), Vec2(5, 3.5), Vec2(4.2, 4.4)}});
  // Five and eight vertices: the grid tries edges four at a time, so these use a second,
  // partly filled group of four.
  odd.world.obstacles.push_back(
      Polygon{{Vec2(1.5, 0.5), Vec2(2.3, 0.6), Vec2(2.5, 1.3), Vec2(1.9, 1.8), Vec2(1.3, 1.2)}});
  Polygon octagon;
  for (int k = 0; k < 8; ++k) {
    const double a = 0.3 + k * std::numbers::pi / 4.0;
    octagon.points.push_back(Vec2(-2.5 + 0.6 * std::cos(a), -1.5 + 0.6 * std::sin(a)));
  }
  odd.world.obstacles.push_back(octagon);
  odd.world.obstacles.push_back(Circle{Vec2(-4, 4), 0.7});
  odd.world.obstacles.push_back(Circle{Vec2(0.5, 0.2), 0.05});
  int discs = 0;
  for (const StaticPrimitive& p : BuildStaticGeometry(odd.world).primitives) {
    discs += p.obstacle == 0 && p.kind == StaticPrimitive::Kind::kCircle;
  }
  EXPECT_EQ(discs, 1);  // the 0.95 degree turn at (0, -3)
  const Tally t = Compare(odd, 60, 1440, 9);
  EXPECT_GT(t.hits, t.beams / 2);
}

TEST(RayCaster, EmptyWorldHasNoReturns) {
  WorldConfig empty;
  CastWorld w(empty);
  float f = 0.0f;
  EXPECT_FALSE(w.grid->Cast(b2Vec2(0, 0), b2Vec2(12, 0), &f));
  EXPECT_FALSE(w.box2d->Cast(b2Vec2(0, 0), b2Vec2(12, 0), &f));
}

TEST(RayCaster, CirclesAreSeenAtTheirTrueRadius) {
  // The fixture is 1 cm larger (the contact skin); both casters see the 0.5 m circle.
  WorldConfig world;
  world.obstacles.push_back(Circle{Vec2(3.0, 0.0), 0.5});
  CastWorld w(world);
  for (internal::RayCaster* c : {w.box2d.get(), w.grid.get()}) {
    float f = 0.0f;
    ASSERT_TRUE(c->Cast(b2Vec2(0, 0), b2Vec2(10, 0), &f));
    EXPECT_NEAR(10.0 * f, 2.5, 1e-6);
    // A ray passing 0.505 m from the centre grazes the skin but misses the circle.
    EXPECT_FALSE(c->Cast(b2Vec2(0, 0.505f), b2Vec2(10, 0.505f), &f));
  }
}

// One 0.5 m box mover with its reference point at (3, 0) at t = 0 (its face toward the
// origin at x = 2.75), moving at `velocity`, in +-10 m bounds; no static obstacles.
Scenario OneBoxMover(const Vec2& velocity) {
  Scenario s;
  MovingObstacle box;
  box.shape.kind = MoverShape::Kind::kBox;
  box.shape.size = Vec2(0.5, 0.5);
  box.motion = MoverMotion::kVelocity;
  box.start = Vec2(3.0, 0.0);
  box.velocity = velocity;
  s.world.movers = {box};
  s.start = Pose2{0.0, 0.0, 0.0};
  s.goal = Pose2{1.0, 1.0, 0.0};
  s.world.bounds = std::pair{Vec2(-10.0, -10.0), Vec2(10.0, 10.0)};
  return s;
}

TEST(RayCaster, MoversAreCastApartAndTheNearerHitKept) {
  // A parked box mover in front of a static wall. The static casters skip every body that is
  // not static (the robot, the movers' kinematic bodies); WithMovers adds the movers at the
  // beam time and keeps the nearer hit.
  Scenario s = OneBoxMover(Vec2::Zero());
  s.world.obstacles.push_back(Box{Vec2(5.0, 0.0), Vec2(0.2, 4.0), 0.0});  // face at x = 4.9
  ASSERT_TRUE(s.Validate(nullptr));
  CastWorld w(s.world);
  internal::MoverWorld movers(s, &w.world, w.robot);
  movers.Advance(0.0, 0.005, BodyPolygon(s.robot));
  float f = 0.0f;
  for (internal::RayCaster* c : {w.box2d.get(), w.grid.get()}) {
    ASSERT_TRUE(c->Cast(b2Vec2(0, 0), b2Vec2(10, 0), &f));
    EXPECT_NEAR(10.0 * f, 4.9, 1e-6);  // the mover's body is not static: not seen here
  }
  for (auto* inner : {&w.box2d, &w.grid}) {
    std::unique_ptr<internal::RayCaster> both = internal::WithMovers(std::move(*inner), &movers);
    both->SetBeamTime(0.0025);
    ASSERT_TRUE(both->Cast(b2Vec2(0, 0), b2Vec2(10, 0), &f));
    EXPECT_NEAR(10.0 * f, 2.75, 1e-6);
    ASSERT_TRUE(both->Cast(b2Vec2(0, 1), b2Vec2(10, 1), &f));  // above the mover: the wall
    EXPECT_NEAR(10.0 * f, 4.9, 1e-6);
    ASSERT_TRUE(both->Cast(b2Vec2(4, 0), b2Vec2(-6, 0), &f));  // from behind: the mover only
    EXPECT_NEAR(10.0 * f, 0.75, 1e-6);
  }
}

// CastBatch against one ray at a time (SetBeamTime, then Cast) for every caster: static
// rays in a bundled world, rays the casters must refuse (zero length, NaN), and a moving
// obstacle that each ray of one batch meets at its own time.
void ExpectBatchAsOneAtATime(internal::RayCaster& batch_caster, internal::RayCaster& single,
                             const std::vector<internal::RayCaster::Ray>& rays, int* hits) {
  std::vector<float> fraction(rays.size(), 1.0f);
  std::unique_ptr<bool[]> hit(new bool[rays.size()]);
  batch_caster.CastBatch(rays.data(), static_cast<int>(rays.size()), hit.get(), fraction.data());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    single.SetBeamTime(rays[i].t);
    float f = 1.0f;
    const bool h = single.Cast(rays[i].p1, rays[i].p2, &f);
    ASSERT_EQ(hit[i], h) << "ray " << i;
    if (h) {
      ASSERT_EQ(fraction[i], f) << "ray " << i;
      ++*hits;
    }
  }
}

TEST(RayCaster, BatchCastsAsOneRayAtATime) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(LoadScenarioFile(std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/clutter.yaml", &s,
                               &error))
      << error;
  CastWorld w(s.world);
  Rng rng(11);
  const auto [lo, hi] = WorldBounds(s);
  std::vector<internal::RayCaster::Ray> rays;
  for (int i = 0; i < 200; ++i) {
    const b2Vec2 p1(static_cast<float>(rng.Uniform(lo.x(), hi.x())),
                    static_cast<float>(rng.Uniform(lo.y(), hi.y())));
    const double a = rng.Uniform(-std::numbers::pi, std::numbers::pi);
    rays.push_back({0.0, p1, b2Vec2(p1.x + static_cast<float>(12.0 * std::cos(a)),
                                    p1.y + static_cast<float>(12.0 * std::sin(a)))});
  }
  rays.push_back({0.0, b2Vec2(1.0f, 1.0f), b2Vec2(1.0f, 1.0f)});  // zero length: no hit
  const float nan = std::numeric_limits<float>::quiet_NaN();
  rays.push_back({0.0, b2Vec2(1.0f, 1.0f), b2Vec2(nan, 1.0f)});  // not finite: no hit
  int hits = 0;
  for (internal::RayCaster* c : {w.box2d.get(), w.grid.get()}) {
    ExpectBatchAsOneAtATime(*c, *c, rays, &hits);
  }
  EXPECT_GT(hits, 200);  // most rays of a cluttered world hit something

  // A box mover crossing the ray's line at 1 m/s: rays cast 0.5 s apart in one batch see it
  // at different ranges, each as one ray at its own time does.
  const Scenario m = OneBoxMover(Vec2(1.0, 0.0));
  ASSERT_TRUE(m.Validate(nullptr));
  CastWorld mw(m.world);
  internal::MoverWorld movers(m, &mw.world, mw.robot);
  movers.Advance(0.0, 2.0, BodyPolygon(m.robot));
  std::vector<internal::RayCaster::Ray> timed;
  for (int i = 0; i < 4; ++i) timed.push_back({0.5 * i, b2Vec2(0, 0), b2Vec2(10, 0)});
  std::unique_ptr<internal::RayCaster> both = internal::WithMovers(std::move(mw.grid), &movers);
  std::vector<float> fraction(timed.size(), 1.0f);
  bool hit[4];
  both->CastBatch(timed.data(), 4, hit, fraction.data());
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(hit[i]);
    EXPECT_NEAR(10.0 * fraction[static_cast<std::size_t>(i)], 2.75 + 0.5 * i, 1e-5) << i;  // face
  }
  int mover_hits = 0;
  ExpectBatchAsOneAtATime(*both, *both, timed, &mover_hits);
  EXPECT_EQ(mover_hits, 4);
}

TEST(RayCaster, CellSizeFollowsTheDensity) {
  // 16 unit boxes spread over 40 m x 40 m: 0.5 sqrt(1600 / 16) = 5 m, capped at 4 m; packed
  // into 4 m x 4 m: 0.5 sqrt(16 / 16) = 0.5 m.
  auto spread = [](double pitch) {
    WorldConfig w;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        w.obstacles.push_back(Box{Vec2(0.5 + pitch * i, 0.5 + pitch * j), Vec2(1.0, 1.0), 0.0});
      }
    }
    return internal::MakeObstacleShapes(BuildStaticGeometry(w));
  };
  EXPECT_DOUBLE_EQ(internal::GridCellSize(spread(13.0)), 4.0);
  EXPECT_NEAR(internal::GridCellSize(spread(1.0)), 0.5 * (4.0 + 0.02) / 4.0, 1e-6);  // skins
}

}  // namespace
}  // namespace depbench::sim
