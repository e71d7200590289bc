// The exact clearance from the robot's body to the static obstacles (docs/simulator.md,
// "Clearance"): Box2D's GJK on the exact shapes, with the candidates found through a grid of
// the shapes' bounding boxes built once per world instead of Box2D's broad phase.
#pragma once

#include <cstdint>
#include <vector>

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "sim/internal/world_builder.h"

namespace depbench::sim::internal {

class StaticClearance {
 public:
  /// `shapes` (the static primitives) must outlive this object; `body` is the true body
  /// polygon in the robot frame (not the inset fixture).
  StaticClearance(const std::vector<ObstacleShape>* shapes, const b2PolygonShape& body);
  StaticClearance(const StaticClearance&) = delete;
  StaticClearance& operator=(const StaticClearance&) = delete;

  /// Metres from the body placed at `body_xf` to the nearest shape, 0 when touching or
  /// overlapping, `search_radius` when nothing is that close. `upper_bound` (m) is a value
  /// the caller knows the clearance not to exceed: only shapes that near are looked at. The
  /// value is the minimum over every shape of b2Distance with Box2D's float inputs, so it
  /// does not depend on which shapes the grid lists or in which order they are measured.
  double Distance(const b2Transform& body_xf, double search_radius, double upper_bound) const;

 private:
  struct Box {
    double lo_x, lo_y, hi_x, hi_y;  // m, the exact shape's bounding box (no skin)
  };
  struct Candidate {
    std::uint32_t shape;
    double gap;  // m, lower bound: the gap between the body's and the shape's boxes
  };
  // Lower bound (m) on the distance from the body's world vertices `v` to polygon `shape`:
  // the largest separation along one of the polygon's edge normals.
  double SeparationBound(const ObstacleShape& shape, const b2Vec2* v, int count) const;
  double Measure(const b2Transform& body_xf, const ObstacleShape& shape) const;

  const std::vector<ObstacleShape>* shapes_;
  b2PolygonShape body_;
  b2DistanceProxy body_proxy_;
  std::vector<Box> boxes_;              // per shape
  std::vector<std::uint32_t> start_;    // per cell, into items_
  std::vector<std::uint32_t> items_;    // shape indices, per cell
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0, inv_cell_ = 1.0;  // m, m, m, 1/m
  int nx_ = 0, ny_ = 0;
  // Scratch, kept so that a warm step loop does not allocate.
  mutable std::vector<std::uint32_t> stamp_;  // per shape: the last query that listed it
  mutable std::uint32_t query_ = 0;
  mutable std::vector<Candidate> candidates_;
};

}  // namespace depbench::sim::internal
