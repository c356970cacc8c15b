#pragma once
// Picking the edges a fillet or chamfer goes on. OCC blends stay analytic only in its
// special cases (plane/plane -> cylinder or plane, plane/cylinder along a circle -> torus
// or cone), and corners where several blended edges meet become B-spline patches, so the
// families choose edges by their curve and by the surfaces on both sides.
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>
#include <functional>
#include <gp_Ax1.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <vector>

#include "synth/part_check.h"

namespace nvd::synth {

struct EdgeInfo {
  TopoDS_Edge edge;
  bool isLine = false;
  bool isCircle = false;
  gp_Dir lineDirection;   // when isLine
  gp_Ax1 circleAxis;      // when isCircle
  double circleRadius = 0;
  gp_Pnt midpoint;
  FaceKind faceA = FaceKind::Other;  // the two faces that share the edge
  FaceKind faceB = FaceKind::Other;
  bool between(FaceKind a, FaceKind b) const {
    return (faceA == a && faceB == b) || (faceA == b && faceB == a);
  }
};

// Edges of `shape` (each once, in the shape's deterministic exploration order) with two
// adjacent faces for which `keep` holds.
std::vector<TopoDS_Edge> selectEdges(const TopoDS_Shape& shape,
                                     const std::function<bool(const EdgeInfo&)>& keep);

// Straight edges parallel to `direction` between two planes, optionally only those whose
// midpoint satisfies `where`.
std::vector<TopoDS_Edge> straightEdgesAlong(const TopoDS_Shape& shape, const gp_Dir& direction,
                                            const std::function<bool(const gp_Pnt&)>& where = {});

// Circular edges coaxial with `axis` between a plane and a cylinder or cone, optionally
// only those with midpoint satisfying `where`.
std::vector<TopoDS_Edge> circularEdgesAround(const TopoDS_Shape& shape, const gp_Ax1& axis,
                                             const std::function<bool(const gp_Pnt&)>& where = {});

// Edges of the outer boundary of the planar face whose outward normal is `normal` and
// which contains `pointOnFace` (e.g. the top rim of a plate).
std::vector<TopoDS_Edge> outerBoundaryOfPlanarFace(const TopoDS_Shape& shape, const gp_Dir& normal,
                                                   const gp_Pnt& pointOnFace);

}  // namespace nvd::synth
