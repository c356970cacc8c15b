#include "fit/brep/step_round_trip.h"

#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <sys/mman.h>
#include <unistd.h>

#include <string>

#include "io/occ_messages.h"

namespace nvd::fit {

std::optional<TopoDS_Shape> stepRoundTrip(const TopoDS_Shape& shape) {
  const int fd = memfd_create("nvd-step-round-trip", 0);
  if (fd < 0) return std::nullopt;
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  std::optional<TopoDS_Shape> out;
  try {
    io::silenceOpenCascadeMessages();
    STEPControl_Writer writer;
    Interface_Static::SetCVal("write.step.unit", "MM");
    if (writer.Transfer(shape, STEPControl_AsIs) == IFSelect_RetDone && writer.Write(path.c_str()) == IFSelect_RetDone) {
      STEPControl_Reader reader;
      if (reader.ReadFile(path.c_str()) == IFSelect_RetDone && reader.TransferRoots() > 0) {
        const TopoDS_Shape read = reader.OneShape();
        if (!read.IsNull()) out = read;
      }
    }
  } catch (const Standard_Failure&) {
    out.reset();
  }
  close(fd);
  return out;
}

}  // namespace nvd::fit
