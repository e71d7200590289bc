// Small synthetic scans for the DEP tests, built in the LiDAR frame.
#pragma once

#include <cmath>
#include <numbers>

#include "planners/geometry.h"
#include "planners/scan.h"

namespace depbench::planners::dep_test {

inline double Deg(double deg) { return deg * std::numbers::pi / 180.0; }

/// N beams, no return anywhere, angles i * 2 pi / N wrapped (Scan's contract).
inline Scan EmptyScan(int n = 360) {
  Scan s;
  s.ranges.assign(static_cast<std::size_t>(n), kNoReturn);
  s.angles.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    s.angles[static_cast<std::size_t>(i)] = WrapAngle(2.0 * std::numbers::pi * i / n);
  }
  return s;
}

/// Beam index of an angle in whole degrees on a 360-beam scan (negative wraps).
inline int Beam(int deg) { return ((deg % 360) + 360) % 360; }

/// Beams from_deg..to_deg (inclusive, CCW, whole degrees, 360-beam scan) at `range`.
inline void SetArc(Scan* s, int from_deg, int to_deg, double range) {
  for (int d = from_deg; d <= to_deg; ++d) s->ranges[static_cast<std::size_t>(Beam(d))] = range;
}

/// A straight wall x = `x` (LiDAR frame) seen by beams from_deg..to_deg: range x / cos(a).
inline void SetWallX(Scan* s, double x, int from_deg, int to_deg) {
  for (int d = from_deg; d <= to_deg; ++d) {
    s->ranges[static_cast<std::size_t>(Beam(d))] = x / std::cos(Deg(d));
  }
}

}  // namespace depbench::planners::dep_test
