// FNV-1a over bit patterns: a state hash that changes with any bit of any value.
#pragma once

#include <bit>
#include <cstdint>

namespace depbench::sim::internal {

class Fnv1a {
 public:
  void Add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xFFu;
      h_ *= 0x100000001B3ull;
    }
  }
  void Add(std::int64_t v) { Add(static_cast<std::uint64_t>(v)); }
  /// The double's bits; +0.0 and -0.0 hash differently, as they are different states.
  void Add(double v) { Add(std::bit_cast<std::uint64_t>(v)); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

}  // namespace depbench::sim::internal
