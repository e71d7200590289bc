// The LiDAR's ray casts (docs/simulator.md, "LiDAR"): Box2D's b2World::RayCast, the reference,
// and a uniform grid over the static obstacles built once per world. Both give the same
// nearest hit, bit for bit: the grid only chooses which shapes to try, and tries them with
// the same Box2D shape functions on the same float shapes.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <box2d/box2d.h>

#include "sim/internal/world_builder.h"
#include "sim/scenario.h"

namespace depbench::sim::internal {

/// Finds the nearest hit of one ray; single-threaded (a caster may keep scratch state).
class RayCaster {
 public:
  virtual ~RayCaster() = default;
  /// The fraction in [0, 1] of the segment p1 -> p2 (world frame, metres) at its nearest hit,
  /// as b2World::RayCast reports it; false when nothing is hit. A ray starting inside a
  /// shape does not see that shape (Box2D's rule).
  virtual bool Cast(const b2Vec2& p1, const b2Vec2& p2, float* fraction) = 0;
  /// The simulated time (s) of the beams cast next, for what moves within a step (the
  /// moving obstacles, sim/internal/movers.h). The static casters ignore it.
  virtual void SetBeamTime(double /*t*/) {}

  /// One ray of a batch: cast at simulated time `t` (s) from p1 to p2.
  struct Ray {
    double t;
    b2Vec2 p1, p2;
  };
  /// Casts `count` rays in order, each as SetBeamTime(t) then Cast would: `hit[i]` and
  /// `fraction[i]` (left as is where nothing is hit) are ray i's. One call per batch keeps
  /// the per-ray dispatch out of the LiDAR's loop.
  virtual void CastBatch(const Ray* rays, int count, bool* hit, float* fraction) {
    for (int i = 0; i < count; ++i) {
      SetBeamTime(rays[i].t);
      hit[i] = Cast(rays[i].p1, rays[i].p2, &fraction[i]);
    }
  }
};

/// b2World::RayCast over the static fixtures, with the circles at their true radius (their
/// fixtures carry kCircleSkin): the reference. The robot (`ignore`) and the moving obstacles
/// are skipped: movers are cast at each beam's own time by WithMovers (movers.h). `shapes`
/// are the static fixtures' shapes (AddObstacleFixtures); both must outlive the caster.
std::unique_ptr<RayCaster> MakeBox2dCaster(const b2World* world, const b2Body* ignore,
                                           const std::vector<ObstacleShape>* shapes);

/// The static shapes through a uniform grid built here, once; Box2D is never asked. Moving
/// obstacles are not in the grid: WithMovers (movers.h) adds them.
std::unique_ptr<RayCaster> MakeGridCaster(const b2World* world, const b2Body* ignore,
                                          const std::vector<ObstacleShape>* shapes);

/// The caster `kind` names.
std::unique_ptr<RayCaster> MakeCaster(LidarCaster kind, const b2World* world, const b2Body* ignore,
                                      const std::vector<ObstacleShape>* shapes);

/// Grid cell edge, metres, for `shapes`: half the spacing of one primitive per cell over
/// their bounding box (0.5 sqrt(area / count)), within [0.25, 4] m, larger when the grid
/// would exceed 2^20 cells. Exposed for the tests and the benchmark.
double GridCellSize(const std::vector<ObstacleShape>& shapes);

}  // namespace depbench::sim::internal
