#include "cad/canonical_shape.h"

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <gp_Trsf.hxx>

#include "core/error.h"

namespace nvd::cad {

CanonicalFrame canonicalFrameOfShape(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, /*useTriangulation=*/false, /*useShapeTolerance=*/false);
  if (box.IsVoid()) throw Error("shape has an empty bounding box");
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  BoundingBox bbox;
  bbox.extend({x0, y0, z0});
  bbox.extend({x1, y1, z1});
  return CanonicalFrame::fromBoundingBox(bbox);
}

TopoDS_Shape transformShapeToCanonical(const TopoDS_Shape& shape, const CanonicalFrame& frame) {
  // canonical = (user - center) * scale: translate first, then scale about the origin.
  gp_Trsf translate;
  translate.SetTranslation(gp_Vec(-frame.center.x(), -frame.center.y(), -frame.center.z()));
  gp_Trsf scale;
  scale.SetScale(gp_Pnt(0, 0, 0), frame.scale);
  gp_Trsf total = scale;
  total.Multiply(translate);
  try {
    BRepBuilderAPI_Transform transform(shape, total, /*copy=*/true);
    if (!transform.IsDone()) throw Error("could not move the shape into the canonical frame");
    return transform.Shape();
  } catch (const Standard_Failure& failure) {
    throw Error(std::string("could not move the shape into the canonical frame: ") + failure.GetMessageString());
  }
}

}  // namespace nvd::cad
