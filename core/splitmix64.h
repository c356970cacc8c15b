#pragma once
// splitmix64: a tiny, well-mixed generator whose stream is identical on every platform (std
// distributions are not). net's random weights (weights/FORMAT.md) and the trainer's toy
// patches draw from it; uniform() takes the top 53 bits.
#include <cstdint>

namespace nvd {

struct SplitMix64 {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }
};

}  // namespace nvd
