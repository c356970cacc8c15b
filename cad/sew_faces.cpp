#include "cad/sew_faces.h"

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <cmath>

namespace nvd::cad {

TopoDS_Shape sewFacesIfUnconnected(const TopoDS_Shape& shape, double relative_tolerance) {
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  int open_edges = 0;
  for (int i = 1; i <= edge_faces.Extent(); ++i) open_edges += edge_faces(i).Extent() == 1;
  if (open_edges == 0) return shape;
  try {
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    if (box.IsVoid()) return shape;
    const double diagonal = std::sqrt(box.SquareExtent());
    BRepBuilderAPI_Sewing sewing(relative_tolerance * diagonal);
    sewing.Add(shape);
    sewing.Perform();
    const TopoDS_Shape sewn = sewing.SewedShape();
    return sewn.IsNull() ? shape : sewn;
  } catch (const Standard_Failure&) {
    return shape;
  }
}

}  // namespace nvd::cad
