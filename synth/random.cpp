#include "synth/random.h"

namespace nvd::synth {

uint64_t mixSeed(uint64_t value) {
  value += 0x9E3779B97F4A7C15ull;
  value = (value ^ (value >> 30)) * 0xBF58476D1CE4E5B9ull;
  value = (value ^ (value >> 27)) * 0x94D049BB133111EBull;
  return value ^ (value >> 31);
}

uint64_t deriveSeed(uint64_t seed, uint64_t stream) {
  if (stream == 0) return seed;
  return mixSeed(mixSeed(seed) ^ (stream * 0xD1B54A32D192ED03ull));
}

SeededRandom::SeededRandom(uint64_t seed) {
  uint64_t s = seed;
  for (uint64_t& word : state_) {
    s = mixSeed(s);
    word = s;
  }
}

static uint64_t rotateLeft(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t SeededRandom::nextBits() {
  const uint64_t result = rotateLeft(state_[1] * 5, 7) * 9;
  const uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotateLeft(state_[3], 45);
  return result;
}

double SeededRandom::unit() { return double(nextBits() >> 11) * 0x1.0p-53; }

double SeededRandom::uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

int SeededRandom::integer(int lo, int hi) {
  if (hi <= lo) return lo;
  // Lemire's multiply-shift: bias below 2^-32 for the small ranges used here.
  const uint64_t span = uint64_t(int64_t(hi) - int64_t(lo) + 1);
  const uint64_t high32 = nextBits() >> 32;
  return lo + int((high32 * span) >> 32);
}

bool SeededRandom::chance(double probability) { return unit() < probability; }

}  // namespace nvd::synth
