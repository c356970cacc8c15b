#pragma once
// Reads a B-Rep from STEP (.step/.stp), IGES (.iges/.igs) or OpenCASCADE (.brep/.brp),
// chosen by extension. A missing, unreadable or empty file throws nvd::Error. IGES faces
// are sewn (sewFacesIfUnconnected), since IGES rarely stores shared edges.
#include <TopoDS_Shape.hxx>
#include <string>

namespace nvd::cad {

TopoDS_Shape readShape(const std::string& path);

}  // namespace nvd::cad
