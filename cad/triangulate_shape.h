#pragma once
// Meshes every face of `shape` with BRepMesh (the triangulation is stored in the shape, as
// OpenCASCADE does). Deflections are absolute, in the shape's units. Analytic faces (plane,
// cylinder, cone, sphere, torus) get `linear_deflection`; free-form faces (B-spline, ...)
// get the coarser of the two and `free_form_deflection`, because BRepMesh's deflection control on
// them costs minutes at fine settings (occt-misc terrain.brep, MAT.brep). Analytic faces
// are meshed first, so shared edges keep their fine discretisation. Faces BRepMesh cannot
// mesh keep no triangulation; callers must have a fallback for them.
#include <TopoDS_Shape.hxx>

namespace nvd::cad {

constexpr double kFreeFormDeflection = 5e-3;

void triangulateShape(const TopoDS_Shape& shape, double linear_deflection, double angular_deflection = 0.2,
                      double free_form_deflection = kFreeFormDeflection);

}  // namespace nvd::cad
