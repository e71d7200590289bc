// Fixed inputs shared by the benchmark programs (STYLE.md 7: one builder, not copies), so
// DEP and VPH are timed on the same scans and every program loads scenarios the same way.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "planners/geometry.h"
#include "planners/scan.h"
#include "sim/scenario.h"
#include "sim/scenario_io.h"

namespace depbench::bench {

using planners::Scan;
using planners::Vec2;

/// A bundled scenario by name (scenarios/<name>.yaml), loaded once; exits 2 when missing.
inline sim::Scenario LoadBundled(const std::string& name) {
  sim::Scenario out;
  std::string error;
  if (!sim::LoadScenarioFile(std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/" + name + ".yaml",
                             &out, &error)) {
    std::cerr << error << "\n";
    std::exit(2);
  }
  return out;
}

/// paper_4_2_corridor, the scenario issue 7 names.
inline const sim::Scenario& Corridor() {
  static const sim::Scenario s = LoadBundled("paper_4_2_corridor");
  return s;
}

struct Post {
  Vec2 centre;
  double radius;  // m
};
struct Segment {
  Vec2 a, b;
};

/// First hit of the unit ray u from the LiDAR (the origin) with a post, metres, or +inf.
inline double RayHit(const Vec2& u, const Post& p) {
  const double along = u.dot(p.centre);
  const double disc = along * along - (p.centre.squaredNorm() - p.radius * p.radius);
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = along - std::sqrt(disc);
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

/// ... with a wall segment.
inline double RayHit(const Vec2& u, const Segment& w) {
  const Vec2 e = w.b - w.a;
  const double den = u.x() * e.y() - u.y() * e.x();
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = (w.a.x() * e.y() - w.a.y() * e.x()) / den;
  const double s = (w.a.x() * u.y() - w.a.y() * u.x()) / den;
  return (t > 0.0 && s >= 0.0 && s <= 1.0) ? t : std::numeric_limits<double>::infinity();
}

/// A 360-beam scan (beam i at i * 2 pi / 360, wrapped to (-pi, pi]) of the shapes, inside a
/// round room of radius `room_m` (returns beyond DEP's d_max that are not collisions).
inline Scan CastScan(const std::vector<Post>& posts, const std::vector<Segment>& walls,
                     double room_m = 6.0) {
  constexpr int kBeams = 360;
  Scan s;
  s.ranges.resize(kBeams);
  s.angles.resize(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const double a = planners::WrapAngle(2.0 * std::numbers::pi * i / kBeams);
    const Vec2 u(std::cos(a), std::sin(a));
    double t = room_m;
    for (const Post& p : posts) t = std::min(t, RayHit(u, p));
    for (const Segment& w : walls) t = std::min(t, RayHit(u, w));
    s.angles[static_cast<std::size_t>(i)] = a;
    s.ranges[static_cast<std::size_t>(i)] = t;
  }
  return s;
}

/// Five obstacles within 2 m of the LiDAR: a wall ahead and four posts, some gaps passable
/// for the 0.8 m robot, some not.
inline Scan ClutterScan() {
  return CastScan({{Vec2(0.2, 1.6), 0.2},
                   {Vec2(-1.5, 0.6), 0.3},
                   {Vec2(-0.9, -1.4), 0.25},
                   {Vec2(1.0, -1.4), 0.2}},
                  {{Vec2(1.6, -0.5), Vec2(1.7, 0.5)}});
}

/// Inside a U 1.8 m wide: about 300 of 360 beams within 2 m (DEP's costliest visibility
/// check, VPH's widest enlargement windows).
inline Scan UScan() {
  return CastScan({}, {{Vec2(1.0, -0.9), Vec2(1.0, 0.9)},
                       {Vec2(-3.0, 0.9), Vec2(1.0, 0.9)},
                       {Vec2(-3.0, -0.9), Vec2(1.0, -0.9)}});
}

/// Open field: every beam a no-return (the cheapest case).
inline Scan OpenScan() {
  Scan s = CastScan({}, {}, 12.0);
  std::fill(s.ranges.begin(), s.ranges.end(), planners::kNoReturn);
  return s;
}

}  // namespace depbench::bench
