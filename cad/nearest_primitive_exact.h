#pragma once
// Reference (slow) nearest-primitive query on the exact B-Rep, for measuring the mesh
// query: distances by BRepExtrema_DistShapeShape to every face, then to the curves and
// corners of the faces that attain the minimum. Rule as in MeshNearestPrimitive: a corner
// within `tolerance` of the minimum distance wins, then a curve, else the closest face.
// Milliseconds per point: use it on a few hundred points, not on a grid.
#include "cad/ground_truth.h"

namespace nvd::cad {

struct ExactNearest {
  int primitive = -1;
  double distance = 0.0;
};

ExactNearest nearestPrimitiveExact(const GroundTruth& gt, const Vec3d& p, double tolerance = 1e-6);

}  // namespace nvd::cad
