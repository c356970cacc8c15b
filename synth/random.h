#pragma once
// The generator's only source of randomness. std distributions are not specified
// bit-for-bit across standard libraries, so every mapping from raw 64-bit draws to numbers
// is written here: the same seed gives the same part with any compiler and library.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace nvd::synth {

// SplitMix64 finaliser: a bijective 64-bit mix, used to seed and to derive sub-seeds.
uint64_t mixSeed(uint64_t value);

// Seed of retry number `attempt` (0 = the seed itself) and of independent streams.
uint64_t deriveSeed(uint64_t seed, uint64_t stream);

// xoshiro256** seeded through SplitMix64.
class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed);

  uint64_t nextBits();
  double unit();                         // [0, 1), 53 random bits
  double uniform(double lo, double hi);  // [lo, hi)
  int integer(int lo, int hi);           // [lo, hi] inclusive
  bool chance(double probability);
  template <class T>
  const T& pick(const std::vector<T>& options) {
    return options[size_t(integer(0, int(options.size()) - 1))];
  }

 private:
  uint64_t state_[4];
};

}  // namespace nvd::synth
