#pragma once
// Vertices where trimmed curves end together (reference notes 5.8, for every pair of curve
// types): the ends of the open curves are clustered (ends closer than `radius` join); a
// cluster that holds ends of two or more curves is a vertex. Its position is the mean of the
// closest-point pairs of its curves (alternating projection from the cluster's centre, the
// curve-curve extremum near the ends), and each end is snapped onto it, so the trims meet
// exactly. EV and FV (the union of the curves' surfaces) are filled.
#include "fit/model/reconstruction.h"

namespace nvd::fit {

// What the stage adds to the curves: the vertices, and the curves with their ends snapped
// onto them and their vertex lists (EV).
struct CurveNetwork {
  std::vector<ReconstructedCurve> curves;
  std::vector<ReconstructedVertex> vertices;
};

CurveNetwork findVertices(std::vector<ReconstructedCurve> curves, double radius);

// The closest pair of points of two curves near `start` (alternating projection).
std::pair<Vec3d, Vec3d> closestPointsNear(const Curve& a, const Curve& b, const Vec3d& start);

}  // namespace nvd::fit
