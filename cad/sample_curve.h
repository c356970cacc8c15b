#pragma once
// Evenly spaced samples along every ground-truth curve, by arc length: each B-Rep edge of a
// curve, of length L, gets N = max(1, ceil(points_per_unit_length * L)) points at arc
// lengths (i + 1/2) L / N (a merged curve has the union of its edges' samples),
// so the spacing is L/N <= 1/density everywhere on the curve and the two ends are not
// duplicated between curves sharing a corner. (The authors' GT sampler degenerates to the
// mesh vertices because of an integer division, reference notes §6; this one does not.)
#include "cad/ground_truth.h"
#include "cad/primitive_samples.h"

namespace nvd::cad {

PrimitiveSamples sampleCurves(const GroundTruth& gt, double points_per_unit_length = 1000.0);

// One edge, `count` points as above, tagged `primitive`; normals hold unit tangents.
PrimitiveSamples sampleEdge(const TopoDS_Edge& edge, size_t count, int primitive);

}  // namespace nvd::cad
