#pragma once
// Nearest ground-truth primitive of a point, the authors' rule (reference notes §3) on our
// fine BRepMesh triangulation: find the closest point on the mesh; if it is a mesh node at
// a corner, the label is the corner; if it is a node or a mesh edge on a curve, the curve;
// otherwise the surface of the closest triangle. "On" is decided by the exact
// Voronoi-region test of the closest-point computation (closestPointOnTriangle), so the
// curve cells are the wedges of points whose foot lies on a crease: a concave crease gets
// no cell on its open side (the bisector is the boundary, as in the reference) but owns
// the wedge on the material side, where it is convex (the grid is unsigned).
//
// Tangent (smooth) curves: the exact rule gives them an empty cell, but a faceted mesh has
// a small crease there whose wedge would take nodes. A foot on a smooth curve therefore goes
// to the adjacent face on whose side of the crease the node lies (the sign of (p - foot)
// against the triangle's in-plane direction away from the crease).
//
// Accuracy: the mesh deviates from the B-Rep by at most the triangulation deflection
// (kTriangulationDeflection = 5e-4 canonical), so labels differ from the exact B-Rep rule
// only within about that distance of a cell boundary; tests/cad measure the agreement
// against BRepExtrema_DistShapeShape.
#include <memory>

#include "cad/feature_mesh.h"
#include "cad/triangle_bvh.h"

namespace nvd::cad {

class MeshNearestPrimitive {
 public:
  struct Result {
    int primitive = -1;   // primitive id, -1 when the mesh is empty
    double distance = 0.0;
    Vec3d foot = Vec3d::Zero();
    int triangle = -1;    // pass back as the hint of the next, nearby query
  };

  // Uses the shape's current triangulation.
  explicit MeshNearestPrimitive(const GroundTruth& gt);
  // Uses a mesh built earlier (e.g. from a coarser triangulation).
  MeshNearestPrimitive(const GroundTruth& gt, FeatureMesh mesh);
  // relative_slack: see TriangleBvh::closest (0 = exact on the mesh).
  Result query(const Vec3d& p, int hint_triangle = -1, double relative_slack = 0.0) const;
  const FeatureMesh& mesh() const { return mesh_; }

 private:
  const GroundTruth& gt_;
  FeatureMesh mesh_;
  std::unique_ptr<TriangleBvh> bvh_;
};

}  // namespace nvd::cad
