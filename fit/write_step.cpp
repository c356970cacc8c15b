#include "fit/write_step.h"

#include <BRepBuilderAPI_Transform.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <gp_Trsf.hxx>

#include "core/error.h"
#include "io/occ_messages.h"

namespace nvd::fit {

TopoDS_Shape shapeToUser(const TopoDS_Shape& canonical, const CanonicalFrame& frame) {
  if (canonical.IsNull()) return canonical;
  gp_Trsf scale, move;
  scale.SetScale(gp_Pnt(0, 0, 0), 1.0 / frame.scale);
  move.SetTranslation(gp_Vec(frame.center.x(), frame.center.y(), frame.center.z()));
  const gp_Trsf toUser = move * scale;  // scale first, then translate
  BRepBuilderAPI_Transform transform(canonical, toUser, Standard_True);
  if (!transform.IsDone()) throw Error("cannot map the B-Rep to user coordinates");
  return transform.Shape();
}

void writeStep(const std::string& path, const TopoDS_Shape& canonical, const CanonicalFrame& frame) {
  if (canonical.IsNull()) throw Error(path + ": cannot write STEP: no shape");
  try {
    const TopoDS_Shape user = shapeToUser(canonical, frame);
    io::silenceOpenCascadeMessages();
    STEPControl_Writer writer;
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    Interface_Static::SetCVal("write.step.unit", "MM");
    writer.Model(Standard_True);
    if (writer.Transfer(user, STEPControl_AsIs) != IFSelect_RetDone)
      throw Error(path + ": cannot write STEP: the shape could not be transferred");
    if (writer.Write(path.c_str()) != IFSelect_RetDone) throw Error(path + ": cannot be written (STEP)");
  } catch (const Standard_Failure& e) {
    throw Error(path + ": cannot write STEP: " + e.GetMessageString());
  }
}

}  // namespace nvd::fit
