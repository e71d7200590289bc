// The small shared helpers of planners/geometry.h and planners/error.h, on hand-computed values.
#include "planners/error.h"
#include "planners/geometry.h"

#include <gtest/gtest.h>

#include <string>

namespace depbench::planners {
namespace {

TEST(Geometry, CrossIsPositiveCounterClockwise) {
  EXPECT_EQ(Cross(Vec2(1.0, 0.0), Vec2(0.0, 1.0)), 1.0);
  EXPECT_EQ(Cross(Vec2(0.0, 1.0), Vec2(1.0, 0.0)), -1.0);
  // 2 * 5 - 3 * 4 = -2; parallel vectors give 0.
  EXPECT_EQ(Cross(Vec2(2.0, 3.0), Vec2(4.0, 5.0)), -2.0);
  EXPECT_EQ(Cross(Vec2(1.0, 2.0), Vec2(2.0, 4.0)), 0.0);
}

TEST(Geometry, PointSegmentDistanceInsideAndBeyondTheEnds) {
  const Vec2 a(0.0, 0.0), b(4.0, 0.0);
  EXPECT_DOUBLE_EQ(PointSegmentDistance(Vec2(1.0, 3.0), a, b), 3.0);   // above the middle
  EXPECT_DOUBLE_EQ(PointSegmentDistance(Vec2(7.0, 4.0), a, b), 5.0);   // past b: 3-4-5 to b
  EXPECT_DOUBLE_EQ(PointSegmentDistance(Vec2(-3.0, -4.0), a, b), 5.0); // before a
  EXPECT_DOUBLE_EQ(PointSegmentDistance(Vec2(2.0, 0.0), a, b), 0.0);   // on it
  // A degenerate segment is its point.
  EXPECT_DOUBLE_EQ(PointSegmentDistance(Vec2(3.0, 4.0), a, a), 5.0);
}

TEST(Error, FailStoresTheMessageAndReturnsFalse) {
  std::string error = "old";
  EXPECT_FALSE(Fail(&error, "key: what is wrong"));
  EXPECT_EQ(error, "key: what is wrong");
  EXPECT_FALSE(Fail(nullptr, "nobody listens"));  // no error string: still false
}

}  // namespace
}  // namespace depbench::planners
