#pragma once
// Edge finishing: the fillet or chamfer a designer would put on an edge set. Rounds make
// cylinders (straight plane/plane edges) and tori (circles between a plane and a
// cylinder); chamfers make planes and cones.
#include <TopoDS_Edge.hxx>
#include <vector>

namespace nvd::synth {

class SeededRandom;
class SolidBuilder;

enum class EdgeFinish { None, Round, Chamfer };

// Rounds the edges with probability pRound, else chamfers them with probability pChamfer;
// the size is drawn in [0.3, 1] * maxSize. Returns what was applied (None if dropped).
EdgeFinish finishEdges(SolidBuilder& part, SeededRandom& rng, const std::vector<TopoDS_Edge>& edges,
                       double maxSize, double pRound, double pChamfer);

}  // namespace nvd::synth
