#pragma once
// Ground-truth Voronoi labels on the R^3 grid of core/grid.h: for every node the nearest
// primitive id (MeshNearestPrimitive; curves [0,Nc), surfaces [Nc,Nc+Ns), corners after)
// and the boundary flag (1 iff any of the 26 in-range neighbours has a different id,
// reference notes §3). The query is exact for the mesh at every node, not only in the
// d <= 0.1 band: each row of nodes seeds its BVH search with the previous node's closest
// triangle, which keeps far-field queries cheap. Parallel over grid rows with TBB.
#include "cad/ground_truth.h"
#include "core/grid.h"

namespace nvd::cad {

struct VoronoiLabels {
  LabelGrid nearest;       // int32 primitive id per node
  BoundaryMask boundary;   // uint8 0/1 per node
  UdfGrid distance;        // 1 channel: unsigned distance to the surface (canonical units)
};

VoronoiLabels computeVoronoiLabels(const GroundTruth& gt, int resolution);

// The 26-neighbour boundary rule alone.
BoundaryMask boundaryOfLabels(const LabelGrid& nearest);

}  // namespace nvd::cad
