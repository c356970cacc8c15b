#pragma once
// The pieces of a candidate curve (an untrimmed intersection) that run along a common
// boundary: the curve is sampled every `step`; a sample is on the boundary when a boundary
// point lies within `reach`; every run of such samples at least `min_length` long becomes a
// trimmed copy of the curve. Gaps shorter than `bridge` between two runs are closed first (a
// few voxels where the grown surfaces did not quite meet do not split an edge). A closed
// conic whose samples are all on the boundary stays closed; a run that wraps past t = 0 is
// kept whole.
#include <vector>

#include "core/kd_tree.h"
#include "fit/primitives/curve.h"

namespace nvd::fit {

std::vector<Curve> trimAlongBoundary(const Curve& candidate, const KdTree& boundary, double reach, double step,
                                     double min_length, double bridge);

}  // namespace nvd::fit
