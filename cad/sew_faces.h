#pragma once
// IGES files usually store every face with its own boundary edges (no shared topology), so
// each edge would touch one face and every vertex would look like a corner. Sewing merges
// coincident edges and vertices (BRepBuilderAPI_Sewing, tolerance a fraction of the bbox
// diagonal); a shape that is already sewn comes back unchanged in topology.
#include <TopoDS_Shape.hxx>

namespace nvd::cad {

// Sews when some edge has exactly one face; returns the input otherwise or on failure.
TopoDS_Shape sewFacesIfUnconnected(const TopoDS_Shape& shape, double relative_tolerance = 1e-5);

}  // namespace nvd::cad
