#include "synth/part_export.h"

#include <BRepTools.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <fstream>
#include <mutex>
#include <sstream>

#include "core/error.h"

namespace nvd::synth {

std::string brepText(const TopoDS_Shape& shape) {
  std::ostringstream out;
  BRepTools::Write(shape, out, Standard_False, Standard_False, TopTools_FormatVersion_VERSION_1);
  return out.str();
}

void writeBrep(const TopoDS_Shape& shape, const std::string& path) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open for writing");
  file << brepText(shape);
  if (!file) throw Error(path + ": write failed");
}

void writeStepAP214(const TopoDS_Shape& shape, const std::string& path) {
  // The STEP translator keeps its settings in process-wide statics.
  static std::mutex stepMutex;
  std::lock_guard<std::mutex> lock(stepMutex);
  STEPControl_Writer writer;
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
    throw Error(path + ": STEP transfer of the part failed");
  if (writer.Write(path.c_str()) != IFSelect_RetDone) throw Error(path + ": cannot write STEP file");
}

}  // namespace nvd::synth
