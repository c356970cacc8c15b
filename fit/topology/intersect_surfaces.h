#pragma once
// Every intersection curve of two fitted surfaces inside the grid cube, for every pair of
// types: OCC's GeomAPI_IntSS (analytic for the quadric pairs it knows, a marched B-spline
// otherwise), converted to fit/ curves. Lines are clipped to the cube, conics are whole;
// general curves become polylines sampled every `step`. Tangent pairs usually give nothing
// or a pair of nearby curves; the caller falls back to the common boundary then.
#include <vector>

#include "fit/primitives/curve.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

std::vector<Curve> intersectSurfaces(const Surface& a, const Surface& b, double step);

}  // namespace nvd::fit
