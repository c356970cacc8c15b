#include "synth/generate_part.h"

#include <Standard_Failure.hxx>

#include "core/error.h"
#include "synth/families.h"
#include "synth/random.h"
#include "synth/solid_builder.h"

namespace nvd::synth {
namespace {
// Stream id for the family draw, distinct from the attempt streams 0..kMaxAttempts-1.
constexpr uint64_t kFamilyStream = 0xFA3111E5ull;

BuiltPart buildFamily(PartFamily family, SeededRandom& rng) {
  switch (family) {
    case PartFamily::Plate: return buildPlate(rng);
    case PartFamily::Bracket: return buildBracket(rng);
    case PartFamily::Flange: return buildFlange(rng);
    case PartFamily::Shaft: return buildShaft(rng);
    case PartFamily::Housing: return buildHousing(rng);
  }
  return {};
}
}  // namespace

const char* familyName(PartFamily family) {
  switch (family) {
    case PartFamily::Plate: return "plate";
    case PartFamily::Bracket: return "bracket";
    case PartFamily::Flange: return "flange";
    case PartFamily::Shaft: return "shaft";
    case PartFamily::Housing: return "housing";
  }
  return "?";
}

PartFamily familyOfSeed(uint64_t seed) {
  SeededRandom rng(deriveSeed(seed, kFamilyStream));
  return PartFamily(rng.integer(0, kPartFamilyCount - 1));
}

GeneratedPart generatePart(uint64_t seed) { return generatePart(seed, familyOfSeed(seed)); }

GeneratedPart generatePart(uint64_t seed, PartFamily family) {
  std::string lastReason = "no attempt made";
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    SeededRandom rng(deriveSeed(seed, uint64_t(attempt)));
    BuiltPart built;
    try {
      built = buildFamily(family, rng);
    } catch (const GenerationFailed& failure) {
      lastReason = failure.what();
      continue;
    } catch (const Standard_Failure& failure) {
      lastReason = std::string("OpenCASCADE: ") + failure.GetMessageString();
      continue;
    }
    PartSummary summary = summarizePart(built.shape);
    if (!summary.acceptable()) {
      lastReason = summary.rejectionReason();
      continue;
    }
    GeneratedPart part;
    part.shape = built.shape;
    part.keptFeatures = built.keptFeatures;
    part.droppedFeatures = built.droppedFeatures;
    part.family = familyName(family);
    part.seed = seed;
    part.attempts = attempt + 1;
    part.summary = summary;
    return part;
  }
  throw Error("synthetic part seed " + std::to_string(seed) + " (" + familyName(family) +
              "): no acceptable part in " + std::to_string(kMaxAttempts) +
              " attempts, last: " + lastReason);
}

}  // namespace nvd::synth
