// Seeded random numbers and seed splits.
#include <gtest/gtest.h>

#include "core/error.h"
#include "synth/random.h"
#include "synth/seed_split.h"

using namespace nvd::synth;

TEST(SynthRandom, MixSeedIsSplitMix64) {
  // First SplitMix64 outputs for state 0 (reference values of the published algorithm).
  EXPECT_EQ(mixSeed(0), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(mixSeed(0x9E3779B97F4A7C15ull), 0x6E789E6AA1B965F4ull);
}

TEST(SynthRandom, SameSeedSameSequenceDifferentSeedDifferent) {
  SeededRandom a(42), b(42), c(43);
  int differences = 0;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.nextBits();
    EXPECT_EQ(x, b.nextBits());
    differences += x != c.nextBits();
  }
  EXPECT_GT(differences, 95);
}

TEST(SynthRandom, DrawsStayInTheirRanges) {
  SeededRandom rng(7);
  int seen[5] = {0, 0, 0, 0, 0};
  double sum = 0;
  for (int i = 0; i < 20000; ++i) {
    const int k = rng.integer(2, 6);
    ASSERT_GE(k, 2);
    ASSERT_LE(k, 6);
    ++seen[k - 2];
    const double u = rng.uniform(-3.0, 5.0);
    ASSERT_GE(u, -3.0);
    ASSERT_LT(u, 5.0);
    sum += rng.unit();
  }
  for (int count : seen) EXPECT_NEAR(count, 4000, 300);  // both ends are reachable
  EXPECT_NEAR(sum / 20000, 0.5, 0.01);
  EXPECT_EQ(rng.integer(3, 3), 3);
}

TEST(SynthRandom, DerivedSeedsDifferFromEachOther) {
  EXPECT_EQ(deriveSeed(5, 0), 5u);
  EXPECT_NE(deriveSeed(5, 1), deriveSeed(5, 2));
  EXPECT_NE(deriveSeed(5, 1), deriveSeed(6, 1));
}

TEST(SynthSeedSplit, BoundariesAreFixed) {
  EXPECT_EQ(splitOfSeed(0), SeedSplit::Train);
  EXPECT_EQ(splitOfSeed(99999), SeedSplit::Train);
  EXPECT_EQ(splitOfSeed(100000), SeedSplit::Validation);
  EXPECT_EQ(splitOfSeed(109999), SeedSplit::Validation);
  EXPECT_EQ(splitOfSeed(110000), SeedSplit::Test);
  EXPECT_STREQ(splitName(SeedSplit::Validation), "val");
  EXPECT_EQ(parseSplitName("test"), SeedSplit::Test);
  EXPECT_THROW(parseSplitName("training"), nvd::Error);
}

TEST(SynthSeedSplit, RangesMayNotCrossSplits) {
  EXPECT_NO_THROW(checkSeedRange(0, 100000, "", false));
  EXPECT_NO_THROW(checkSeedRange(0, 100000, "train", false));
  EXPECT_THROW(checkSeedRange(0, 100001, "", false), nvd::Error);
  EXPECT_NO_THROW(checkSeedRange(0, 100001, "", true));
  EXPECT_THROW(checkSeedRange(99999, 2, "val", false), nvd::Error);
  EXPECT_NO_THROW(checkSeedRange(100000, 10000, "val", false));
  EXPECT_THROW(checkSeedRange(109999, 2, "val", false), nvd::Error);
  EXPECT_NO_THROW(checkSeedRange(110000, 5, "test", false));
  EXPECT_THROW(checkSeedRange(5, 0, "", false), nvd::Error);
  EXPECT_THROW(checkSeedRange(~0ull, 2, "", false), nvd::Error);
}
