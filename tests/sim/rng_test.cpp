// sim::Rng: reproducible, the documented mixing, uniform and normal moments.
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "sim/rng.h"

namespace depbench::sim {
namespace {

TEST(Rng, Mix64IsSplitMix64) {
  // SplitMix64's first output from state 0 (Vigna's reference): 0xE220A8397B1DCDAF.
  EXPECT_EQ(Mix64(0), 0xE220A8397B1DCDAFull);
}

TEST(Rng, SameSeedSameSequenceOtherSeedOther) {
  Rng a(123), b(123), c(124);
  int same_as_c = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    same_as_c += x == c.NextU64() ? 1 : 0;
  }
  EXPECT_EQ(same_as_c, 0);
  Rng n1(5), n2(5);
  for (int i = 0; i < 101; ++i) EXPECT_EQ(n1.Normal(), n2.Normal());  // odd count: the spare too
}

TEST(Rng, StreamsAreSeparate) {
  EXPECT_NE(StreamSeed(1, static_cast<std::uint64_t>(Stream::kLidarRange)),
            StreamSeed(1, static_cast<std::uint64_t>(Stream::kLidarDropout)));
  EXPECT_NE(StreamSeed(1, 1), StreamSeed(2, 1));
  EXPECT_EQ(StreamSeed(9, 3), StreamSeed(9, 3));
}

TEST(Rng, UniformMomentsAndRange) {
  Rng rng(2024);
  constexpr int kN = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / kN;
  // Mean 1/2, sd of the mean sqrt(1/12 / n) = 0.00065: 5 sd = 0.0033. Variance 1/12 =
  // 0.083333; sd of the sample variance sqrt(1/180 / n) = 0.00017: 5 sd = 0.00085.
  EXPECT_NEAR(mean, 0.5, 0.0033);
  EXPECT_NEAR(sum_sq / kN - mean * mean, 1.0 / 12.0, 0.00085);
  for (int i = 0; i < 1000; ++i) {
    const double v = rng.Uniform(-2.0, 3.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 3.0);
  }
}

TEST(Rng, NormalMoments) {
  Rng rng(77);
  constexpr int kN = 200000;
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  int beyond_2 = 0;
  for (int i = 0; i < kN; ++i) {
    const double z = rng.Normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum_sq += z * z;
    sum_4 += z * z * z * z;
    beyond_2 += std::abs(z) > 2.0 ? 1 : 0;
  }
  const double mean = sum / kN;
  // Mean 0 +/- 5 / sqrt(n) = 0.011; variance 1 +/- 5 sqrt(2 / n) = 0.016; fourth moment
  // 3 +/- 5 sqrt(96 / n) = 0.11; P(|z| > 2) = 0.0455 +/- 5 sqrt(0.0434 / n) = 0.0023.
  EXPECT_NEAR(mean, 0.0, 0.011);
  EXPECT_NEAR(sum_sq / kN - mean * mean, 1.0, 0.016);
  EXPECT_NEAR(sum_4 / kN, 3.0, 0.11);
  EXPECT_NEAR(static_cast<double>(beyond_2) / kN, 0.0455, 0.0023);
}

}  // namespace
}  // namespace depbench::sim
