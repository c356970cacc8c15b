#pragma once
// Whether a cell wraps a surface or sits in the wedge outside a convex edge or corner. A
// face's cell holds band nodes on both sides of it: among the nodes whose foot points
// (p + d g) fall in one bucket, some lie on one side and some on the other, so their offsets
// from the foot point in opposite directions. The nodes of a curve's or vertex's Voronoi
// cell all lie outside the solid, inside the wedge, so no two of their offsets are more
// than the wedge's angle apart (less than 180 degrees minus the dihedral angle). The share is
// taken over buckets (a voxel wide) holding at least two nodes farther than a third of a
// voxel from their foot; a pair counts as opposite when the angle between the offsets
// exceeds 120 degrees. A face thinner than two voxels has nodes on one side only and reads
// as one-sided (the design's thin-wall limit).
#include <vector>

#include "core/grid.h"

namespace nvd::fit {

double twoSidedShare(const UdfGrid& udf, const std::vector<size_t>& nodes);

}  // namespace nvd::fit
