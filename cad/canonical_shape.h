#pragma once
// The B-Rep moved into the canonical frame (core/frame.h): bbox centre at the origin,
// bbox diagonal 1.6. The bbox is OpenCASCADE's optimal (tight) box of the exact geometry,
// not the loose tolerance-enlarged one, so the frame does not depend on meshing.
#include <TopoDS_Shape.hxx>

#include "core/frame.h"

namespace nvd::cad {

CanonicalFrame canonicalFrameOfShape(const TopoDS_Shape& shape);

// A copy of `shape` with every coordinate mapped by frame.toCanonical (geometry is
// rebuilt, so no scaled location survives in the result).
TopoDS_Shape transformShapeToCanonical(const TopoDS_Shape& shape, const CanonicalFrame& frame);

}  // namespace nvd::cad
