// Timing one Plan() call (docs/metrics.md, "Planner time").
#pragma once

#include <utility>

namespace depbench::sim::internal {

/// Microseconds one call took by each clock.
struct CallTimes {
  double wall_us = 0.0;
  double cpu_us = 0.0;
};

/// Calls `fn` between two readings of each clock, the thread CPU clock outermost: a CPU-time
/// read is a system call (about 1.2 us on our VM), the wall clock a vDSO read (about 30 ns),
/// so the wall interval holds `fn` alone and the CPU interval `fn`, the two wall reads and the
/// CPU clock's own floor. `cpu_now` and `wall_now` return microseconds.
template <class CpuNow, class WallNow, class Fn>
auto TimeCall(CpuNow&& cpu_now, WallNow&& wall_now, Fn&& fn, CallTimes* times) {
  const double c0 = cpu_now();
  const double w0 = wall_now();
  auto result = std::forward<Fn>(fn)();
  const double w1 = wall_now();
  const double c1 = cpu_now();
  times->wall_us = w1 - w0;
  times->cpu_us = c1 - c0;
  return result;
}

}  // namespace depbench::sim::internal
