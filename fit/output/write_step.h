#pragma once
// A canonical-frame B-Rep written as STEP AP214 in the user's units. The canonical frame is
// canonical = (user - center) * scale (core/frame.h), so the shape is mapped back by the
// similarity user = canonical / scale + center (a gp_Trsf with scale; BRepBuilderAPI_Transform
// rebuilds the geometry, so no scaled location reaches the file). Lengths are written as
// millimetres (a point cloud carries no unit; the numbers are the user's).
#include <TopoDS_Shape.hxx>
#include <string>

#include "core/frame.h"

namespace nvd::fit {

// The shape in user coordinates.
TopoDS_Shape shapeToUser(const TopoDS_Shape& canonical, const CanonicalFrame& frame);

// Throws nvd::Error naming the file when the shape cannot be transferred or written.
void writeStep(const std::string& path, const TopoDS_Shape& canonical, const CanonicalFrame& frame);

}  // namespace nvd::fit
