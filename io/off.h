#pragma once
// Object File Format meshes: an "OFF" line (also COFF/NOFF/CNOFF; the counts may share it),
// "nv nf ne", nv vertex lines (x y z, extra columns ignored), nf face lines "n i0 .. i(n-1)"
// (trailing colour ignored). '#' starts a comment. Polygons are fan-triangulated.
#include <string>

#include "core/geometry.h"

namespace nvd::io {

TriangleMesh readOff(const std::string& path);
void writeOff(const std::string& path, const TriangleMesh& mesh);

}  // namespace nvd::io
