// Seeded random numbers with the project's own transforms: std:: distributions differ
// between standard libraries, so we never use them for anything that feeds a result.
#pragma once

#include <cstdint>

namespace depbench::sim {

/// SplitMix64 finaliser: mixes a 64-bit value into a well-spread one.
std::uint64_t Mix64(std::uint64_t x);

/// The seed of one noise source from a run seed and a fixed per-source stream id.
std::uint64_t StreamSeed(std::uint64_t run_seed, std::uint64_t stream_id);

/// Fixed stream ids, one per noise source. Never renumber: seeds would change.
enum class Stream : std::uint64_t {
  kLidarRange = 1,
  kLidarDropout = 2,
  kLeftEncoder = 3,
  kRightEncoder = 4,
  kStartJitter = 5,
  kObstacleJitter = 6,
  kScenarioFamily = 7,
};

/// xoshiro256** generator seeded through SplitMix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t NextU64();
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi);
  /// Standard normal by Box-Muller (our own transform; one value per call, the pair's
  /// second value is kept for the next call).
  double Normal();

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace depbench::sim
