#pragma once
// How much of the input a B-Rep explains: the share of points that lie within `within` of its
// faces. A valid solid can still be the wrong one (a missing surface lets the labelling close
// the part over a gap, or keep a sliver); the input points say so without a ground truth.
//
// The faces are triangulated (deflection within / 4) and the triangles sampled at spacing
// within / 2; a point counts when a sample lies within `within`: always when it is up to
// 0.9 x within from the faces, never beyond within.
#include <TopoDS_Shape.hxx>
#include <vector>

#include "core/geometry.h"

namespace nvd::fit {

// Per point, 1 when it lies within `within` of the shape's faces (all 0 for a shape without faces).
std::vector<char> pointsOnFaces(const TopoDS_Shape& shape, const std::vector<Vec3f>& points, double within);

// The share of pointsOnFaces: 0 for a shape without faces; 1 when there are no points.
double shareOfPointsOnFaces(const TopoDS_Shape& shape, const std::vector<Vec3f>& points, double within);

}  // namespace nvd::fit
