#pragma once
// Meshes every face of `shape` with BRepMesh (the triangulation is stored in the shape, as
// OpenCASCADE does). Deflections are absolute, in the shape's units. Faces BRepMesh cannot
// mesh keep no triangulation; callers must have a fallback for them.
#include <TopoDS_Shape.hxx>

namespace nvd::cad {

void triangulateShape(const TopoDS_Shape& shape, double linear_deflection, double angular_deflection = 0.2);

}  // namespace nvd::cad
