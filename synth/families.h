#pragma once
// One builder per part family (plate.cpp, bracket.cpp, ...). Each draws its dimensions and
// features from `rng` and returns the finished solid, or throws GenerationFailed when its
// base body cannot be built. Units are millimetres.
#include "synth/solid_builder.h"

namespace nvd::synth {

class SeededRandom;

BuiltPart buildPlate(SeededRandom& rng);
BuiltPart buildBracket(SeededRandom& rng);
BuiltPart buildFlange(SeededRandom& rng);
BuiltPart buildShaft(SeededRandom& rng);
BuiltPart buildHousing(SeededRandom& rng);

}  // namespace nvd::synth
