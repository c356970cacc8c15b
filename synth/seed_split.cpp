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

void checkSeedRange(uint64_t first, uint64_t count, const std::string& requiredSplit, bool allowMixed) {
  if (count == 0) throw Error("--count must be at least 1");
  if (first > std::numeric_limits<uint64_t>::max() - (count - 1))
    throw Error("--seed " + std::to_string(first) + " --count " + std::to_string(count) +
                ": seed range overflows 64 bits");
  const uint64_t last = first + (count - 1);
  const std::string range = "seeds " + std::to_string(first) + ".." + std::to_string(last);
  const SeedSplit firstSplit = splitOfSeed(first), lastSplit = splitOfSeed(last);
  if (!requiredSplit.empty()) {
    const SeedSplit wanted = parseSplitName(requiredSplit);
    if (firstSplit != wanted || lastSplit != wanted) {
      const std::string end = wanted == SeedSplit::Test ? std::string("") : std::to_string(lastSeedOf(wanted));
      throw Error(range + " are not all in split '" + requiredSplit + "' (" + std::to_string(firstSeedOf(wanted)) +
                  ".." + end + ")");
    }
  } else if (firstSplit != lastSplit && !allowMixed) {
    throw Error(range + " cross from split '" + splitName(firstSplit) + "' into '" + splitName(lastSplit) +
                "'; pass --allow-mixed-splits if that is intended");
  }
}

}  // namespace nvd::synth
