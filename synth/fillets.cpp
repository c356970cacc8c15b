#include "synth/fillets.h"

#include "synth/random.h"
#include "synth/solid_builder.h"

namespace nvd::synth {

EdgeFinish finishEdges(SolidBuilder& part, SeededRandom& rng, const std::vector<TopoDS_Edge>& edges,
                       double maxSize, double pRound, double pChamfer) {
  const double u = rng.unit();
  const double size = rng.uniform(0.3, 1.0) * maxSize;
  if (edges.empty() || maxSize <= 0.2) return EdgeFinish::None;
  if (u < pRound) return part.round(edges, size) ? EdgeFinish::Round : EdgeFinish::None;
  if (u < pRound + pChamfer) return part.chamfer(edges, size) ? EdgeFinish::Chamfer : EdgeFinish::None;
  return EdgeFinish::None;
}

}  // namespace nvd::synth
