#include "synth/seed_split.h"

#include <limits>

#include "core/error.h"

namespace nvd::synth {

SeedSplit splitOfSeed(uint64_t seed) {
  if (seed < kFirstValidationSeed) return SeedSplit::Train;
  if (seed < kFirstTestSeed) return SeedSplit::Validation;
  return SeedSplit::Test;
}

const char* splitName(SeedSplit split) {
  switch (split) {
    case SeedSplit::Train: return "train";
    case SeedSplit::Validation: return "val";
    case SeedSplit::Test: return "test";
  }
  return "?";
}

SeedSplit parseSplitName(const std::string& name) {
  if (name == "train") return SeedSplit::Train;
  if (name == "val") return SeedSplit::Validation;
  if (name == "test") return SeedSplit::Test;
  throw Error("--split '" + name + "': expected train, val or test");
}

uint64_t firstSeedOf(SeedSplit split) {
  switch (split) {
    case SeedSplit::Train: return 0;
    case SeedSplit::Validation: return kFirstValidationSeed;
    case SeedSplit::Test: return kFirstTestSeed;
  }
  return 0;
}

uint64_t lastSeedOf(SeedSplit split) {
  switch (split) {
    case SeedSplit::Train: return kFirstValidationSeed - 1;
    case SeedSplit::Validation: return kFirstTestSeed - 1;
    case SeedSplit::Test: return std::numeric_limits<uint64_t>::max();
  }
  return 0;
}

}  // namespace nvd::synth
