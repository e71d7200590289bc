// Synthetic scans for the VPH tests: uniform beams, all at range_max unless set.
#pragma once

#include <cmath>
#include <numbers>

#include "planners/scan.h"

namespace depbench::planners::vph_test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

/// N uniform beams, every range `range` (default: 12 m, i.e. the sensor's limit).
inline Scan UniformScan(int n, double range = 12.0) {
  Scan scan;
  scan.range_min = 0.15;
  scan.range_max = 12.0;
  scan.ranges.assign(static_cast<std::size_t>(n), range);
  scan.angles.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double a = i * 2.0 * std::numbers::pi / n;
    if (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
    scan.angles[static_cast<std::size_t>(i)] = a;
  }
  return scan;
}

/// Sets beams [first, last] (may wrap past 0) to `range`.
inline void SetBeams(Scan* scan, int first, int last, double range) {
  const int n = static_cast<int>(scan->size());
  for (int k = first;; k = (k + 1) % n) {
    scan->ranges[static_cast<std::size_t>(k)] = range;
    if (k == last) break;
  }
}

}  // namespace depbench::planners::vph_test
