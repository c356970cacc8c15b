#pragma once
// A B-Rep's faces triangulated (BRepMesh_IncrementalMesh) and written as a binary PLY mesh
// with per-vertex colours, one colour per face label (e.g. the surface each face lies on),
// for a quick look in any mesh viewer. Vertices are not shared between faces, so every face
// keeps its own colour. Coordinates are mapped back to the user's units.
#include <TopoDS_Shape.hxx>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/geometry.h"

namespace nvd::fit {

struct BRepMesh {
  TriangleMesh mesh;             // user coordinates
  std::vector<int> vertex_face;  // per vertex, the face index (TopExp::MapShapes order)
};

// deflection: linear deflection in canonical units (angular 0.3 rad).
BRepMesh triangulateBRep(const TopoDS_Shape& canonical, const CanonicalFrame& frame, double deflection = 2e-3);

// face_labels: per face (TopExp::MapShapes order) its label, coloured by label (a label < 0
// is grey); empty: each face its own colour. Throws nvd::Error naming the file.
void writeBRepMeshPly(const std::string& path, const TopoDS_Shape& canonical, const CanonicalFrame& frame,
                      const std::vector<int>& face_labels = {}, double deflection = 2e-3);

}  // namespace nvd::fit
