#include "cad/triangulate_shape.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IMeshTools_Parameters.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <algorithm>

namespace nvd::cad {
namespace {

bool isAnalytic(const TopoDS_Face& face) {
  switch (BRepAdaptor_Surface(face).GetType()) {
    case GeomAbs_Plane:
    case GeomAbs_Cylinder:
    case GeomAbs_Cone:
    case GeomAbs_Sphere:
    case GeomAbs_Torus:
      return true;
    default:
      return false;
  }
}

void mesh(const TopoDS_Shape& shape, double deflection, double angle) {
  IMeshTools_Parameters params;
  params.Deflection = deflection;
  params.Angle = angle;
  params.Relative = Standard_False;
  params.InParallel = Standard_True;
  try {
    BRepMesh_IncrementalMesh mesher(shape, params);
  } catch (const Standard_Failure&) {
    // Faces left without triangulation are handled by the callers' fallbacks.
  }
}

}  // namespace

void triangulateShape(const TopoDS_Shape& shape, double linear_deflection, double angular_deflection,
                      double free_form_deflection) {
  // A coarser triangulation left from an earlier call would be kept by BRepMesh; drop it.
  BRepTools::Clean(shape);
  BRep_Builder builder;
  TopoDS_Compound analytic, free_form;
  builder.MakeCompound(analytic);
  builder.MakeCompound(free_form);
  bool any_free_form = false;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    bool analytic_face = false;
    try {
      analytic_face = isAnalytic(face);
    } catch (const Standard_Failure&) {
    }
    builder.Add(analytic_face ? analytic : free_form, face);
    any_free_form |= !analytic_face;
  }
  mesh(analytic, linear_deflection, angular_deflection);
  if (any_free_form)
    mesh(free_form, std::max(linear_deflection, free_form_deflection), std::max(angular_deflection, 0.2));
}

}  // namespace nvd::cad
