#include "fit/support_fit_error.h"

#include <limits>

namespace nvd::fit {

double supportWeightedFitError(const Reconstruction& model) {
  double weighted = 0, nodes = 0;
  for (const ReconstructedSurface& s : model.surfaces) {
    weighted += s.error * double(s.nodes.size());
    nodes += double(s.nodes.size());
  }
  return nodes > 0 ? weighted / nodes : std::numeric_limits<double>::infinity();
}

}  // namespace nvd::fit
