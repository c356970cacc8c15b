#pragma once
// Ground-truth Voronoi labels on the R^3 grid of core/grid.h: for every node the nearest
// primitive id (MeshNearestPrimitive; curves [0,Nc), surfaces [Nc,Nc+Ns), corners after)
// and the boundary flag (1 iff any of the 26 in-range neighbours has a different id,
// reference notes §3). Parallel over grid rows with TBB; each row seeds its BVH search with
// the previous node's closest triangle.
//
// Two meshes: a coarse one (deflection kFarFieldDeflection, angle kFarFieldAngle) is asked
// first; where it says the node is farther than kExactBand + kFarFieldDeflection from the
// part, its label is kept: the cheaper far-field label. Every node with d <= kExactBand is
// answered on the fine mesh (kTriangulationDeflection), which agrees with the exact B-Rep
// rule (tests/cad). Far-field error: a bisector sheet leaving a curved face moves by about
// d * (facet angle), so far labels near such sheets can differ; measured on mal_vis.brep
// (R=64), 0.6% of the far nodes differ from the fine-mesh label. Against the exact
// BRepExtrema rule at random R=64 nodes (300 in the band, 100 beyond): band agreement
// 1.000 on mal_vis, screw.step, MODERN_Table_1 and 0.990 on Pump_Nut; far field 0.92-1.00
// (Pump_Nut's far misses are mostly near-ties that flip with the exact query's tolerance). The far field is where
// cylinder axes and sphere centres sit, whose queries touch a whole ring of triangles, so
// the coarse mesh makes it ~2x cheaper.
//
// VoronoiLabeller builds the two meshes once and labels any box of nodes (core/node_box.h)
// with the same per-node rule; computeVoronoiLabels is the labeller over the whole grid. A
// 34^3 box (a 32^3 training patch plus a 1-node margin) holds the 26 neighbours of every patch
// node, so the patch's boundary flags equal the whole grid's.
#include <memory>

#include "cad/ground_truth.h"
#include "core/grid.h"
#include "core/node_box.h"

namespace nvd::cad {

constexpr double kExactBand = 0.1;
constexpr double kFarFieldDeflection = 5e-3;
constexpr double kFarFieldAngle = 0.2;
// Far-field queries may be (1 + slack)-approximate on the coarse mesh (a node is far when
// even d / (1 + slack) exceeds the band). Off: measured on Top.brep at R=128, slack 0.02
// cut the time 16.4 s -> 5.7 s but speckled the far labels (boundary nodes 20.7% -> 23.3%),
// and 0.005 gave no speed-up.
constexpr double kFarFieldSlack = 0.0;

struct VoronoiLabels {
  LabelGrid nearest;       // int32 primitive id per node
  BoundaryMask boundary;   // uint8 0/1 per node
  UdfGrid distance;        // 1 channel: unsigned distance to the surface (canonical units)
  size_t far_field_nodes = 0;  // nodes labelled on the coarse mesh
};

class MeshNearestPrimitive;

class VoronoiLabeller {
 public:
  // Re-meshes gt.shape coarsely for the far field, then restores the standard
  // (kTriangulationDeflection) triangulation. Keeps references into gt: gt must outlive the
  // labeller. Throws nvd::Error for a shape with no meshable face.
  explicit VoronoiLabeller(const GroundTruth& gt);
  ~VoronoiLabeller();

  // The labels at the nodes of `box` of the R^3 grid, as grids of resolution box.edge. Nodes
  // outside the grid get id -1, distance +inf and flag 0; the boundary rule counts only
  // neighbours inside both the grid and the box, so it is exact for every node whose 26
  // neighbours lie in the box or off the grid. Throws nvd::Error for a resolution outside
  // [2, 1024] or an empty box.
  VoronoiLabels label(int resolution, const NodeBox& box) const;

 private:
  std::unique_ptr<MeshNearestPrimitive> coarse_, fine_;
};

// Re-meshes gt.shape coarsely for the far field, then restores the standard
// (kTriangulationDeflection) triangulation. Throws nvd::Error for a shape with no meshable
// face (e.g. a wire-only file) or a resolution outside [2, 1024].
VoronoiLabels computeVoronoiLabels(const GroundTruth& gt, int resolution);

// The 26-neighbour boundary rule alone: over a whole grid, or over the labels of `box` of the
// R^3 grid (neighbours outside the grid or the box do not count).
BoundaryMask boundaryOfLabels(const LabelGrid& nearest);
BoundaryMask boundaryOfLabels(const LabelGrid& nearest, int resolution, const NodeBox& box);

}  // namespace nvd::cad
