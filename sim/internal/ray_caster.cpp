#include "sim/internal/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "sim/internal/cell_buckets.h"

namespace depbench::sim::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A shape is listed in every cell its outline comes within this of, metres. A hit point is
// within ~1e-5 m of its shape in Box2D's float arithmetic, so the margin makes the lists
// cover every shape a ray can hit in a cell, whatever the rounding of the grid walk.
constexpr double kCellMargin = 1e-3;

b2Transform Identity() {
  b2Transform xf;
  xf.SetIdentity();  // the static ground body's transform: position 0, angle 0
  return xf;
}

// The nearest static hit through b2World::RayCast. Box2D clips the ray at each fraction
// returned, so the last one kept is the nearest. Circles are measured again at their true
// radius (the fixture's is kCircleSkin larger), from the same input Box2D gave the fixture.
class NearestHit final : public b2RayCastCallback {
 public:
  NearestHit(const std::vector<ObstacleShape>* shapes, const b2Vec2& p1, const b2Vec2& p2)
      : shapes_(shapes), p1_(p1), p2_(p2) {}

  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    const b2Body* body = fixture->GetBody();
    // -1: ignore this fixture, go on. The robot and the moving obstacles are not static.
    if (body->GetType() != b2_staticBody) return -1.0f;
    const ObstacleShape& shape = ShapeOf(*fixture, *shapes_);
    if (shape.is_circle) {
      b2RayCastInput in;
      in.p1 = p1_;
      in.p2 = p2_;
      in.maxFraction = hit_ ? fraction_ : 1.0f;  // the tree's clip: the last fraction kept
      b2RayCastOutput out;
      if (!shape.circle.RayCast(&out, in, body->GetTransform(), 0)) return -1.0f;
      fraction = out.fraction;
    }
    hit_ = true;
    fraction_ = fraction;
    return fraction;
  }
  bool hit() const { return hit_; }
  float fraction() const { return fraction_; }

 private:
  const std::vector<ObstacleShape>* shapes_;
  b2Vec2 p1_, p2_;
  bool hit_ = false;
  float fraction_ = 1.0f;
};

// Box2D asserts (aborts) on a ray of zero float length; such a ray (or one with non-finite
// ends) sees nothing.
bool CastableRay(const b2Vec2& p1, const b2Vec2& p2) {
  const b2Vec2 seg = p2 - p1;
  return std::isfinite(seg.x) && std::isfinite(seg.y) && seg.LengthSquared() > 0.0f;
}

class Box2dCaster final : public RayCaster {
 public:
  Box2dCaster(const b2World* world, const std::vector<ObstacleShape>* shapes)
      : world_(world), shapes_(shapes) {}
  bool Cast(const b2Vec2& p1, const b2Vec2& p2, float* fraction) override {
    if (!CastableRay(p1, p2)) return false;
    NearestHit hit(shapes_, p1, p2);
    world_->RayCast(&hit, p1, p2);
    *fraction = hit.fraction();
    return hit.hit();
  }

 private:
  const b2World* world_;
  const std::vector<ObstacleShape>* shapes_;
};

// True when the convex polygon comes within `margin` of the box [lo, hi] (separating axes:
// the box's two and the polygon's edge normals).
bool PolygonNearBox(const b2PolygonShape& poly, const b2Vec2& lo, const b2Vec2& hi, double margin) {
  double pxlo = kInf, pxhi = -kInf, pylo = kInf, pyhi = -kInf;
  for (int i = 0; i < poly.m_count; ++i) {
    pxlo = std::min(pxlo, static_cast<double>(poly.m_vertices[i].x));
    pxhi = std::max(pxhi, static_cast<double>(poly.m_vertices[i].x));
    pylo = std::min(pylo, static_cast<double>(poly.m_vertices[i].y));
    pyhi = std::max(pyhi, static_cast<double>(poly.m_vertices[i].y));
  }
  if (pxlo > hi.x + margin || pxhi < lo.x - margin || pylo > hi.y + margin || pyhi < lo.y - margin) {
    return false;
  }
  for (int i = 0; i < poly.m_count; ++i) {
    const double nx = poly.m_normals[i].x, ny = poly.m_normals[i].y;
    const double face = nx * poly.m_vertices[i].x + ny * poly.m_vertices[i].y;
    // The box corner farthest against the normal: the box lies beyond the face by this.
    const double nearest = nx * (nx > 0.0 ? lo.x : hi.x) + ny * (ny > 0.0 ? lo.y : hi.y);
    if (nearest - face > margin) return false;
  }
  return true;
}

bool CircleNearBox(const b2CircleShape& c, const b2Vec2& lo, const b2Vec2& hi, double margin) {
  const double dx = std::max({0.0, lo.x - static_cast<double>(c.m_p.x),
                              static_cast<double>(c.m_p.x) - hi.x});
  const double dy = std::max({0.0, lo.y - static_cast<double>(c.m_p.y),
                              static_cast<double>(c.m_p.y) - hi.y});
  const double reach = static_cast<double>(c.m_radius) + margin;
  return dx * dx + dy * dy <= reach * reach;
}

// Four floats a vector (SSE here, NEON on arm64): one operation per lane is the scalar one.
using Float4 = float __attribute__((vector_size(16)));
constexpr int kLanes = 4;
constexpr int kPolygonVectors = (b2_maxPolygonVertices + kLanes - 1) / kLanes;

// The static shapes as the grid tries them: Box2D's floats, copied once.
struct GridShape {
  int count = 0;              // polygon vertices; 0 for a circle
  // Vertex i and edge normal i in lane i % 4 of vector i / 4; lanes past `count` are 0.
  Float4 vertex_x[kPolygonVectors] = {}, vertex_y[kPolygonVectors] = {};
  Float4 normal_x[kPolygonVectors] = {}, normal_y[kPolygonVectors] = {};
  b2Vec2 center;              // circle, m
  float radius = 0.0f;        // circle, m (the true radius)
};

// The exact tests below compute in float with Box2D's operations in Box2D's order
// (b2PolygonShape::RayCast, b2CircleShape::RayCast with the ground body's identity
// transform), so that a hit is the same float fraction; tests/sim/ray_caster_test.cpp checks
// it beam by beam. `d` is p2 - p1; `t_max` the nearest hit so far.

// Where the ray enters a convex polygon: the parameter interval [0, t_max] clipped by each
// edge's half-plane (Cyrus and Beck, "Generalized two- and three-dimensional clipping",
// Computers & Graphics 3(1), 1978). A ray that starts inside never enters: no hit.
// Every edge's distance, rate and their quotient are computed first, four edges to an
// operation: the divisions then no longer wait, one after the other, on the clipping below.
bool EnterPolygon(const GridShape& g, const b2Vec2& p1, const b2Vec2& d, float t_max, float* t) {
  float inside[kPolygonVectors * kLanes], rate[kPolygonVectors * kLanes];
  float quotient[kPolygonVectors * kLanes];
  const int vectors = (g.count + kLanes - 1) / kLanes;
  for (int j = 0; j < vectors; ++j) {
    // Signed distance of p1 inside each edge, and the rate at which the ray leaves it.
    const Float4 in = g.normal_x[j] * (g.vertex_x[j] - p1.x) + g.normal_y[j] * (g.vertex_y[j] - p1.y);
    const Float4 r = g.normal_x[j] * d.x + g.normal_y[j] * d.y;
    const Float4 q = in / r;  // unused where r is 0
    std::memcpy(inside + j * kLanes, &in, sizeof in);
    std::memcpy(rate + j * kLanes, &r, sizeof r);
    std::memcpy(quotient + j * kLanes, &q, sizeof q);
  }
  float lower = 0.0f, upper = t_max;
  bool entered = false;
  for (int i = 0; i < g.count; ++i) {
    if (rate[i] == 0.0f) {
      if (inside[i] < 0.0f) return false;  // parallel to the edge and outside it
    } else if (rate[i] < 0.0f && inside[i] < lower * rate[i]) {
      lower = quotient[i];  // entering this half-plane later
      entered = true;
    } else if (rate[i] > 0.0f && inside[i] < upper * rate[i]) {
      upper = quotient[i];  // leaving it sooner
    }
    if (upper < lower) return false;
  }
  if (!entered) return false;
  *t = lower;
  return true;
}

// Where the ray meets a circle: the smaller root of |p1 + t d - c|^2 = r^2, when in [0, t_max].
bool EnterCircle(const GridShape& g, const b2Vec2& p1, const b2Vec2& d, float t_max, float* t) {
  const float sx = p1.x - g.center.x, sy = p1.y - g.center.y;
  const float b = (sx * sx + sy * sy) - g.radius * g.radius;
  const float c = sx * d.x + sy * d.y;
  const float dd = d.x * d.x + d.y * d.y;
  const float sigma = c * c - dd * b;
  if (sigma < 0.0f || dd < b2_epsilon) return false;
  const float a = -(c + std::sqrt(sigma));
  if (!(0.0f <= a && a <= t_max * dd)) return false;
  *t = a / dd;
  return true;
}

// Static shapes in a uniform grid of square cells over their bounding box. A ray walks the
// cells it crosses in order (Amanatides and Woo, "A fast voxel traversal algorithm for ray
// tracing", Eurographics 1987), tries each shape listed there once, and stops at the first
// cell that ends beyond the nearest hit so far: no shape met later can be nearer.
class GridCaster final : public RayCaster {
 public:
  explicit GridCaster(const std::vector<ObstacleShape>* shapes)
      : shapes_(shapes), stamp_(shapes->size(), 0) {
    Build();
  }

  bool Cast(const b2Vec2& p1, const b2Vec2& p2, float* fraction) override {
    if (!CastableRay(p1, p2)) return false;
    return CastStatic(p1, p2, fraction);
  }
  void CastBatch(const Ray* rays, int count, bool* hit, float* fraction) override {
    // The static grid ignores the beam time; Cast is final here, so called directly.
    for (int i = 0; i < count; ++i) hit[i] = Cast(rays[i].p1, rays[i].p2, &fraction[i]);
  }

 private:
  struct Entry {
    double lo_x, lo_y, hi_x, hi_y;  // the shape's bounding box grown by kCellMargin, m
  };

  void Build() {
    const std::vector<ObstacleShape>& shapes = *shapes_;
    nx_ = ny_ = 0;
    if (shapes.empty()) return;
    double lo_x = kInf, lo_y = kInf, hi_x = -kInf, hi_y = -kInf;
    boxes_.resize(shapes.size());
    grid_shapes_.resize(shapes.size());
    const b2Transform xf = Identity();
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      b2AABB box;
      GridShape& g = grid_shapes_[i];
      if (shapes[i].is_circle) {
        shapes[i].circle.ComputeAABB(&box, xf, 0);
        g.center = shapes[i].circle.m_p;
        g.radius = shapes[i].circle.m_radius;
      } else {
        g.count = shapes[i].polygon.m_count;
        for (int k = 0; k < g.count; ++k) {
          g.vertex_x[k / kLanes][k % kLanes] = shapes[i].polygon.m_vertices[k].x;
          g.vertex_y[k / kLanes][k % kLanes] = shapes[i].polygon.m_vertices[k].y;
          g.normal_x[k / kLanes][k % kLanes] = shapes[i].polygon.m_normals[k].x;
          g.normal_y[k / kLanes][k % kLanes] = shapes[i].polygon.m_normals[k].y;
        }
        // The polygon's vertices, without the skin ComputeAABB would add.
        box.lowerBound = box.upperBound = shapes[i].polygon.m_vertices[0];
        for (int k = 1; k < shapes[i].polygon.m_count; ++k) {
          box.lowerBound = b2Min(box.lowerBound, shapes[i].polygon.m_vertices[k]);
          box.upperBound = b2Max(box.upperBound, shapes[i].polygon.m_vertices[k]);
        }
      }
      boxes_[i] = {box.lowerBound.x - kCellMargin, box.lowerBound.y - kCellMargin,
                   box.upperBound.x + kCellMargin, box.upperBound.y + kCellMargin};
      lo_x = std::min(lo_x, boxes_[i].lo_x);
      lo_y = std::min(lo_y, boxes_[i].lo_y);
      hi_x = std::max(hi_x, boxes_[i].hi_x);
      hi_y = std::max(hi_y, boxes_[i].hi_y);
    }
    cell_ = GridCellSize(shapes);
    inv_cell_ = 1.0 / cell_;
    x0_ = lo_x;
    y0_ = lo_y;
    nx_ = std::max(1, static_cast<int>(std::ceil((hi_x - lo_x) * inv_cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi_y - lo_y) * inv_cell_)));
    x1_ = x0_ + nx_ * cell_;
    y1_ = y0_ + ny_ * cell_;
    const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    BuildCellBuckets(
        cells, shapes.size(),
        [&](std::size_t i, const auto& emit) {
          const int ix0 = CellX(boxes_[i].lo_x), ix1 = CellX(boxes_[i].hi_x);
          const int iy0 = CellY(boxes_[i].lo_y), iy1 = CellY(boxes_[i].hi_y);
          for (int iy = iy0; iy <= iy1; ++iy) {
            for (int ix = ix0; ix <= ix1; ++ix) {
              const b2Vec2 clo(static_cast<float>(x0_ + ix * cell_), static_cast<float>(y0_ + iy * cell_));
              const b2Vec2 chi(static_cast<float>(x0_ + (ix + 1) * cell_),
                               static_cast<float>(y0_ + (iy + 1) * cell_));
              const bool near = shapes[i].is_circle
                                    ? CircleNearBox(shapes[i].circle, clo, chi, kCellMargin)
                                    : PolygonNearBox(shapes[i].polygon, clo, chi, kCellMargin);
              if (near) emit(static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix));
            }
          }
        },
        &start_, &items_);
  }

  // The cell column / row holding x / y, clamped to the grid (truncation is the floor for
  // the points inside; those outside are clamped anyway).
  int CellX(double x) const {
    return std::clamp(static_cast<int>((x - x0_) * inv_cell_), 0, nx_ - 1);
  }
  int CellY(double y) const {
    return std::clamp(static_cast<int>((y - y0_) * inv_cell_), 0, ny_ - 1);
  }

  bool CastStatic(const b2Vec2& p1, const b2Vec2& p2, float* fraction) {
    if (nx_ == 0) return false;
    const double ox = p1.x, oy = p1.y;
    const double dx = static_cast<double>(p2.x) - ox, dy = static_cast<double>(p2.y) - oy;
    // 1/d, or +-inf along an axis the ray does not move on (the slab tests then read the
    // origin's side of each wall through inf * (wall - origin)).
    const double inv_x = 1.0 / dx, inv_y = 1.0 / dy;
    // The part of the ray inside the grid, as parameters [t_in, t_out] of p1 + t (p2 - p1);
    // a sensor inside the grid (the usual case) starts in its own cell.
    double t_in = 0.0, t_out = 1.0;
    const bool inside = ox >= x0_ && ox <= x1_ && oy >= y0_ && oy <= y1_;
    if (!inside &&
        (!Slab(ox, inv_x, x0_, x1_, &t_in, &t_out) || !Slab(oy, inv_y, y0_, y1_, &t_in, &t_out))) {
      return false;
    }
    int ix = CellX(ox + t_in * dx), iy = CellY(oy + t_in * dy);
    const int step_x = dx > 0.0 ? 1 : -1, step_y = dy > 0.0 ? 1 : -1;
    const std::ptrdiff_t cell_step_x = step_x, cell_step_y = step_y * static_cast<std::ptrdiff_t>(nx_);
    // Parameter of the next vertical / horizontal cell border, and between two of them.
    double next_x = kInf, next_y = kInf, delta_x = kInf, delta_y = kInf;
    if (dx != 0.0) {
      next_x = (x0_ + (ix + (dx > 0.0 ? 1 : 0)) * cell_ - ox) * inv_x;
      delta_x = cell_ * std::fabs(inv_x);
    }
    if (dy != 0.0) {
      next_y = (y0_ + (iy + (dy > 0.0 ? 1 : 0)) * cell_ - oy) * inv_y;
      delta_y = cell_ * std::fabs(inv_y);
    }
    if (++ray_ == 0) {  // the stamps wrapped: forget them all
      std::fill(stamp_.begin(), stamp_.end(), 0);
      ray_ = 1;
    }
    const GridShape* shapes = grid_shapes_.data();
    const Entry* boxes = boxes_.data();
    std::uint32_t* stamp = stamp_.data();
    const b2Vec2 d = p2 - p1;
    float best = 1.0f;  // as Box2D's tree clips the ray: at the nearest hit so far
    bool hit = false;
    double t_best = 1.0;  // the fraction of the nearest hit so far (1: none)
    std::size_t c = static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix);
    for (;;) {
      const std::uint32_t end = start_[c + 1];
      for (std::uint32_t k = start_[c]; k < end; ++k) {
        const std::uint32_t i = items_[k];
        if (stamp[i] == ray_) continue;
        stamp[i] = ray_;
        // A cheap test before Box2D's exact one: the segment up to the nearest hit so far
        // meets the shape's box (grown by kCellMargin, which covers the rounding).
        double a = 0.0, b = t_best;
        if (!Slab(ox, inv_x, boxes[i].lo_x, boxes[i].hi_x, &a, &b) ||
            !Slab(oy, inv_y, boxes[i].lo_y, boxes[i].hi_y, &a, &b)) {
          continue;
        }
        float t = 0.0f;
        const bool h = shapes[i].count == 0 ? EnterCircle(shapes[i], p1, d, best, &t)
                                            : EnterPolygon(shapes[i], p1, d, best, &t);
        if (h) {
          best = t;
          t_best = static_cast<double>(t);
          hit = true;
        }
      }
      const double t_exit = std::min(next_x, next_y);
      if (t_best <= t_exit || t_exit >= t_out) break;  // nothing later can be nearer
      // To the next cell across the nearer border, by selects: which border comes first is a
      // coin toss for a diagonal ray, and a mispredicted branch costs more than both ways.
      const bool across_x = next_x < next_y;
      ix += across_x ? step_x : 0;
      iy += across_x ? 0 : step_y;
      if (static_cast<unsigned>(ix) >= static_cast<unsigned>(nx_) ||
          static_cast<unsigned>(iy) >= static_cast<unsigned>(ny_)) {
        break;
      }
      next_x = across_x ? next_x + delta_x : next_x;
      next_y = across_x ? next_y : next_y + delta_y;
      c += static_cast<std::size_t>(across_x ? cell_step_x : cell_step_y);  // modulo 2^64: back a cell too
    }
    *fraction = best;
    return hit;
  }

  // Narrows [t_in, t_out] to where o + t d lies in [lo, hi], given inv = 1/d; false when
  // nothing is left. With d = 0 (inv infinite) the origin's side decides: inside, the
  // bounds go to -inf and +inf; outside, both to the same infinity (or NaN), and fail.
  static bool Slab(double o, double inv, double lo, double hi, double* t_in, double* t_out) {
    double a = (lo - o) * inv, b = (hi - o) * inv;
    if (a > b) std::swap(a, b);
    // NaN (0 * inf: the origin on the wall of an axis the ray does not move on) counts as
    // inside: the comparisons below leave the bounds as they were.
    if (a > *t_in) *t_in = a;
    if (b < *t_out) *t_out = b;
    return *t_in <= *t_out;
  }

  const std::vector<ObstacleShape>* shapes_;
  std::vector<Entry> boxes_;          // per shape
  std::vector<GridShape> grid_shapes_;  // per shape
  std::vector<std::uint32_t> start_;  // per cell, into items_
  std::vector<std::uint32_t> items_;  // shape indices
  std::vector<std::uint32_t> stamp_;  // per shape: the last ray that tried it
  std::uint32_t ray_ = 0;
  double x0_ = 0.0, y0_ = 0.0, x1_ = 0.0, y1_ = 0.0;  // grid bounds, m
  double cell_ = 1.0, inv_cell_ = 1.0;                // m, 1/m
  int nx_ = 0, ny_ = 0;
};

}  // namespace

double GridCellSize(const std::vector<ObstacleShape>& shapes) {
  if (shapes.empty()) return 1.0;
  double lo_x = kInf, lo_y = kInf, hi_x = -kInf, hi_y = -kInf;
  const b2Transform xf = Identity();
  for (const ObstacleShape& s : shapes) {
    b2AABB box;
    if (s.is_circle) {
      s.circle.ComputeAABB(&box, xf, 0);
    } else {
      s.polygon.ComputeAABB(&box, xf, 0);
    }
    lo_x = std::min(lo_x, static_cast<double>(box.lowerBound.x));
    lo_y = std::min(lo_y, static_cast<double>(box.lowerBound.y));
    hi_x = std::max(hi_x, static_cast<double>(box.upperBound.x));
    hi_y = std::max(hi_y, static_cast<double>(box.upperBound.y));
  }
  const double w = std::max(hi_x - lo_x, 1e-3), h = std::max(hi_y - lo_y, 1e-3);
  // Half the spacing of one primitive per cell: measured best on the corridor and clutter
  // runs (docs/performance.md); the cost is flat within a factor of two either way.
  double cell = std::clamp(0.5 * std::sqrt(w * h / static_cast<double>(shapes.size())), 0.25, 4.0);
  constexpr double kMaxCells = 1 << 20;
  if (w * h / (cell * cell) > kMaxCells) cell = std::sqrt(w * h / kMaxCells);
  return cell;
}

std::unique_ptr<RayCaster> MakeBox2dCaster(const b2World* world, const b2Body* /*ignore*/,
                                           const std::vector<ObstacleShape>* shapes) {
  return std::make_unique<Box2dCaster>(world, shapes);
}

std::unique_ptr<RayCaster> MakeGridCaster(const b2World* /*world*/, const b2Body* /*ignore*/,
                                          const std::vector<ObstacleShape>* shapes) {
  return std::make_unique<GridCaster>(shapes);
}

std::unique_ptr<RayCaster> MakeCaster(LidarCaster kind, const b2World* world, const b2Body* ignore,
                                      const std::vector<ObstacleShape>* shapes) {
  if (kind == LidarCaster::kBox2d) return MakeBox2dCaster(world, ignore, shapes);
  return MakeGridCaster(world, ignore, shapes);
}

}  // namespace depbench::sim::internal
