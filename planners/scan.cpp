#include "planners/scan.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "planners/geometry.h"

namespace depbench::planners {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Largest full-circle layout built, beams: a 0.0036 degree spacing, beyond any scanner.
constexpr long kMaxBeams = 100000;

}  // namespace

bool IsFullCircle(const Scan& scan) {
  const std::size_t n = scan.ranges.size();
  if (scan.angles.size() != n) return true;
  for (std::size_t i = 0; i < n; ++i) {
    const double expected = kTwoPi * static_cast<double>(i) / static_cast<double>(n);
    if (!(std::abs(WrapAngle(scan.angles[i] - expected)) <= 1e-9)) return false;
  }
  return true;
}

bool FullCircleMemo::IsFullCircle(const Scan& scan) {
  // Bytes, not ==: a byte-equal copy of a remembered layout closes the circle as it did
  // (NaN is never remembered), and a -0.0 for 0.0 only takes the full check below.
  if (valid_ && scan.ranges.size() == beams_ && scan.angles.size() == angles_.size() &&
      (angles_.empty() || std::memcmp(scan.angles.data(), angles_.data(),
                                      angles_.size() * sizeof(double)) == 0)) {
    return true;
  }
  if (!planners::IsFullCircle(scan)) return false;
  valid_ = true;
  beams_ = scan.ranges.size();
  angles_.assign(scan.angles.begin(), scan.angles.end());
  return true;
}

Scan ToFullCircle(const Scan& scan) {
  const std::size_t n = scan.ranges.size();
  if (n < 2 || scan.angles.size() != n) return scan;
  double span = 0.0;  // unwrapped, first to last beam
  for (std::size_t i = 1; i < n; ++i) span += WrapAngle(scan.angles[i] - scan.angles[i - 1]);
  const double increment = span / static_cast<double>(n - 1);
  if (!std::isfinite(increment) || !(increment > 1e-9)) return scan;
  const long slots = std::clamp(std::lround(kTwoPi / increment), static_cast<long>(n), kMaxBeams);
  Scan out;
  out.range_min = scan.range_min;
  out.range_max = scan.range_max;
  out.stamp_s = scan.stamp_s;
  out.ranges.assign(static_cast<std::size_t>(slots), kNoReturn);
  out.angles.resize(static_cast<std::size_t>(slots));
  for (long k = 0; k < slots; ++k) {
    out.angles[static_cast<std::size_t>(k)] =
        WrapAngle(kTwoPi * static_cast<double>(k) / static_cast<double>(slots));
  }
  const double slot_width = kTwoPi / static_cast<double>(slots);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(scan.angles[i])) continue;
    long k = std::lround(WrapAngle(scan.angles[i]) / slot_width) % slots;
    if (k < 0) k += slots;
    double& slot = out.ranges[static_cast<std::size_t>(k)];
    const double d = scan.ranges[i];
    if (d != kNoReturn && (slot == kNoReturn || d < slot)) slot = d;
  }
  return out;
}

}  // namespace depbench::planners
