#pragma once
// How closely a model's surfaces follow the points they claim: each surface's fit error (the
// mean distance of its support points) weighted by its support nodes,
//   E = sum_s e_s n_s / sum_s n_s.
// Two models of one input, cut on different boundaries, compare on it: a cell cut across two
// faces leaves a compromise surface or RANSAC facets, which fit their points worse than the
// faces' own surfaces do (bench/results/network.md, "Both boundaries").
#include "fit/model/reconstruction.h"

namespace nvd::fit {

// Infinity for a model with no supported surface.
double supportWeightedFitError(const Reconstruction& model);

}  // namespace nvd::fit
