#pragma once
// Fixed seed ranges of the synthetic corpus, so train, validation and test parts never mix:
//   train      seeds 0 .. 99999
//   validation seeds 100000 .. 109999
//   test       seeds 110000 and above
#include <cstdint>
#include <string>

namespace nvd::synth {

enum class SeedSplit { Train, Validation, Test };

constexpr uint64_t kFirstValidationSeed = 100000;
constexpr uint64_t kFirstTestSeed = 110000;

SeedSplit splitOfSeed(uint64_t seed);
const char* splitName(SeedSplit split);        // "train", "val", "test"
SeedSplit parseSplitName(const std::string& name);  // throws nvd::Error on anything else
uint64_t firstSeedOf(SeedSplit split);
// Last seed of the split; UINT64_MAX for test.
uint64_t lastSeedOf(SeedSplit split);

// Throws nvd::Error unless the seeds [first, first + count) are non-empty, do not overflow,
// and lie in `requiredSplit` when one is named ("" = any) or else in a single split, unless
// allowMixed.
void checkSeedRange(uint64_t first, uint64_t count, const std::string& requiredSplit, bool allowMixed);

}  // namespace nvd::synth
