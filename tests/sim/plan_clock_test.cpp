// TimeCall's order of clock reads: the CPU clock outside the wall clock, so that the wall
// interval holds the call alone (docs/metrics.md, "Planner time").
#include <string>

#include <gtest/gtest.h>

#include "sim/internal/plan_clock.h"

namespace depbench::sim::internal {
namespace {

TEST(PlanClock, WallReadsInsideCpuReads) {
  // Each clock read and the call append to the log and advance a shared tick; every read
  // returns the tick it was taken at, in microseconds.
  std::string log;
  double tick = 0.0;
  auto cpu = [&] {
    log += 'c';
    return tick += 1.0;
  };
  auto wall = [&] {
    log += 'w';
    return tick += 10.0;
  };
  CallTimes times;
  const int result = TimeCall(cpu, wall, [&] {
    log += 'f';
    tick += 100.0;
    return 7;
  }, &times);
  EXPECT_EQ(result, 7);
  EXPECT_EQ(log, "cwfwc");
  // c0 = 1, w0 = 11, call to 111, w1 = 121, c1 = 122.
  EXPECT_DOUBLE_EQ(times.wall_us, 110.0);
  EXPECT_DOUBLE_EQ(times.cpu_us, 121.0);
}

}  // namespace
}  // namespace depbench::sim::internal
