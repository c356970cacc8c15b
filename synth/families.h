#pragma once
// One builder per part family (plate.cpp, bracket.cpp, ...). Each draws its dimensions and
// features from `rng` and returns the finished solid, or throws GenerationFailed when its
// base body cannot be built. Units are millimetres.
#include <TopoDS_Shape.hxx>

namespace nvd::synth {

class SeededRandom;

TopoDS_Shape buildPlate(SeededRandom& rng);
TopoDS_Shape buildBracket(SeededRandom& rng);
TopoDS_Shape buildFlange(SeededRandom& rng);
TopoDS_Shape buildShaft(SeededRandom& rng);
TopoDS_Shape buildHousing(SeededRandom& rng);

}  // namespace nvd::synth
