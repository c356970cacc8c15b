#include "fit/output/write_step.h"

#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <StepData_StepModel.hxx>
#include <TCollection_HAsciiString.hxx>
#include <Standard_Failure.hxx>
#include <gp_Trsf.hxx>

#include "core/error.h"
#include "io/occ_messages.h"

namespace nvd::fit {

namespace {
constexpr const char* kStepTimeStamp = "1970-01-01T00:00:00";
}  // namespace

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
    // OCC stamps FILE_NAME with the wall-clock time, the one byte range that would differ
    // between two runs of the same input; a fixed stamp keeps model.step a pure function of the
    // shape (reruns and caches compare files byte for byte; the folder's mtime has the date).
    APIHeaderSection_MakeHeader header(writer.Model());
    header.SetTimeStamp(new TCollection_HAsciiString(kStepTimeStamp));
    if (writer.Write(path.c_str()) != IFSelect_RetDone) throw Error(path + ": cannot be written (STEP)");
  } catch (const Standard_Failure& e) {
    throw Error(path + ": cannot write STEP: " + e.GetMessageString());
  }
}

}  // namespace nvd::fit
