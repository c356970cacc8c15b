#pragma once
// The curves where two adjacent surfaces meet, trimmed to their common boundary (the
// midpoints of the contacts between their grown nodes, fit/cells/common_boundaries.h).
// Candidates: (1) the exact intersection curves (fit/topology/intersect_surfaces.h), each cut to the
// runs that follow the boundary; (2) the line, circle or ellipse fitted to the boundary
// points, which is what a tangent joint (a fillet meeting a face) has when the fitted
// surfaces miss tangency and their exact intersection is empty or a pair of slivers; it
// must lie within a quarter of the joint tolerance of both surfaces on average. Pieces with
// fewer than 10 boundary points within the joint tolerance are slivers and dropped.
// Each candidate set is scored by the share of boundary points within `joint` of its trimmed
// curves, less 0.05 per extra piece and 0.1 for a general (polyline) curve, and the better
// set wins; a set covering less than 30 % of the boundary gives no curve (the pair is then
// not confirmed as adjacent).
#include <vector>

#include "fit/primitives/fit_tolerances.h"
#include "fit/model/reconstruction.h"

namespace nvd::fit {

std::vector<ReconstructedCurve> curvesBetween(const Surface& a, const Surface& b, const std::vector<Vec3d>& boundary,
                                              const FitTolerances& tolerances);

}  // namespace nvd::fit
