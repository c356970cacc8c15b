#pragma once
// A shape written as STEP and read back, in memory (an anonymous memory file, nothing on
// disk). The reader rebuilds every edge's pcurves and tolerances as a CAD import does, and on
// the arrangement's split faces that turns shapes OCC's checker rejects (a merged solid, or
// UnifySameDomain's result) into ones it accepts: measured on synthetic test parts, three
// merged solids BRepCheck_Analyzer called invalid were valid after the round trip.
// Units are kept (written and read as millimetres). nullopt when the write or read fails.
#include <optional>

#include <TopoDS_Shape.hxx>

namespace nvd::fit {

std::optional<TopoDS_Shape> stepRoundTrip(const TopoDS_Shape& shape);

}  // namespace nvd::fit
