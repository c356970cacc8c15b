#pragma once
// Random mechanical parts for the synthetic corpus (see synth/README.md).
//
// generatePart(seed) is deterministic: the family comes from the seed, and attempt k uses
// sub-seed deriveSeed(seed, k). An attempt whose finished part is not acceptable (see
// PartSummary::acceptable: valid single solid, 6..80 faces, analytic faces only, positive
// volume) is discarded and the next sub-seed tried.
//
// Seed splits (never mixed): train 0..99999, validation 100000..109999, test 110000+.
#include <TopoDS_Shape.hxx>
#include <cstdint>
#include <string>
#include <vector>

#include "synth/part_check.h"

namespace nvd::synth {

enum class PartFamily { Plate, Bracket, Flange, Shaft, Housing };
constexpr int kPartFamilyCount = 5;
const char* familyName(PartFamily family);  // "plate", "bracket", "flange", "shaft", "housing"
PartFamily familyOfSeed(uint64_t seed);

struct GeneratedPart {
  TopoDS_Shape shape;
  std::string family;
  uint64_t seed = 0;
  int attempts = 1;      // 1 = the seed's first attempt was accepted
  PartSummary summary;   // of `shape`; acceptable() holds
  int keptFeatures = 0;   // optional features of the accepted attempt that were built
  int droppedFeatures = 0;  // and those skipped because OCC failed or validity broke
};

constexpr int kMaxAttempts = 24;

// Throws nvd::Error if no attempt yields an acceptable part.
GeneratedPart generatePart(uint64_t seed);
// Same, with the family given instead of drawn from the seed.
GeneratedPart generatePart(uint64_t seed, PartFamily family);

}  // namespace nvd::synth
