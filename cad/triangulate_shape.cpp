#include "cad/triangulate_shape.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <IMeshTools_Parameters.hxx>
#include <Standard_Failure.hxx>

namespace nvd::cad {

void triangulateShape(const TopoDS_Shape& shape, double linear_deflection, double angular_deflection) {
  // A coarser triangulation left from an earlier call would be kept by BRepMesh; drop it.
  BRepTools::Clean(shape);
  IMeshTools_Parameters params;
  params.Deflection = linear_deflection;
  params.Angle = angular_deflection;
  params.Relative = Standard_False;
  params.InParallel = Standard_True;
  try {
    BRepMesh_IncrementalMesh mesher(shape, params);
  } catch (const Standard_Failure&) {
    // Faces left without triangulation are handled by the callers' fallbacks.
  }
}

}  // namespace nvd::cad
